#include "sweeps/executor.hpp"

#include <omp.h>
#include <sched.h>

#include <algorithm>
#include <cstdio>
#include <chrono>
#include <condition_variable>
#include <cstdlib>
#include <deque>
#include <exception>
#include <mutex>
#include <thread>

#include "api/run_case.hpp"
#include "sweeps/checkpoint_store.hpp"
#include "sweeps/snapshot_writer.hpp"

#include <H5Cpp.h>
#include <memory>

namespace erosion {

int usable_cores() {
  int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  cpu_set_t mask;
  if (sched_getaffinity(0, sizeof(mask), &mask) == 0) cores = std::max(1, CPU_COUNT(&mask));
  // EROSION_CORES caps it (a machine shared with other jobs, the test suite's parallel tests):
  // more threads than cores make OpenMP's spinning barriers crawl.
  if (const char* env = std::getenv("EROSION_CORES")) {
    char* end = nullptr;
    const long n = std::strtol(env, &end, 10);
    if (end != env && *end == '\0' && n >= 1) cores = std::min<long>(cores, n);
  }
  return cores;
}

PoolLayout plan_pool(int cores, int requested_jobs, std::size_t case_count) {
  PoolLayout p;
  cores = std::max(cores, 1);
  int jobs = requested_jobs > 0 ? requested_jobs : cores;
  jobs = static_cast<int>(std::min<std::size_t>(jobs, std::max<std::size_t>(case_count, 1)));
  p.workers = std::max(jobs, 1);
  p.threads_per_case = std::max(1, cores / p.workers);
  return p;
}

namespace {

class CaseObserver : public Observer {
 public:
  CaseObserver(const std::atomic<bool>& stop, const std::atomic<bool>& abort, std::mutex& print,
               const SnapshotOptions& snapshots, const CheckpointOptions& checkpoints)
      : stop_(stop), abort_(abort), print_(print), snapshots_(snapshots), checkpoints_(checkpoints) {}
  void start(const CaseSpec& c) {
    id_ = c.id;
    history_ = c.history_key;
    writer_.reset();
  }
  bool cancelled() const override { return stop_.load() || abort_.load(); }
  void note(const std::string& line) override {
    std::lock_guard<std::mutex> lock(print_);
    std::fprintf(stderr, "  %s: %s\n", id_.c_str(), line.c_str());
  }
  double snapshot_interval_s() const override { return snapshots_.interval_s; }
  bool wants_checkpoints() const override { return !checkpoints_.dir.empty() && !history_.empty(); }
  void save_checkpoint(const StateArchive& a) override {
    try {
      write_checkpoint(checkpoint_path(checkpoints_.dir, history_), a, checkpoints_.code_version, history_);
    } catch (const std::exception& e) {  // the case goes on; only a resume would lose
      note(std::string("checkpoint not written: ") + e.what());
    } catch (const H5::Exception& e) {
      note("checkpoint not written: " + e.getDetailMsg());
    }
  }
  bool load_checkpoint(StateArchive& a) override {
    std::string why;
    const bool ok = read_checkpoint(checkpoint_path(checkpoints_.dir, history_), a, checkpoints_.code_version,
                                    history_, why);
    if (!ok && !why.empty()) note("checkpoint not used: " + why);
    return ok;
  }
  void snapshot(const Snapshot& s) override {
    try {
      if (!writer_) writer_ = std::make_unique<SnapshotWriter>(snapshots_.dir, id_);
      writer_->write(s);
    } catch (const std::exception& e) {  // a snapshot lost is reported, the case goes on
      note(std::string("snapshot ") + std::to_string(s.index) + " not written: " + e.what());
    } catch (const H5::Exception& e) {
      note(std::string("snapshot ") + std::to_string(s.index) + " not written: " + e.getDetailMsg());
    }
  }

 private:
  const std::atomic<bool>& stop_;
  const std::atomic<bool>& abort_;  // on_done threw: the run is being torn down
  std::mutex& print_;
  const SnapshotOptions& snapshots_;
  const CheckpointOptions& checkpoints_;
  std::string id_, history_;
  std::unique_ptr<SnapshotWriter> writer_;
};

// Test hook: EROSION_TEST_CASE_DELAY_MS slows every case, so that tests can
// interrupt a sweep part-way through. Unset in normal use.
int test_case_delay_ms() {
  const char* v = std::getenv("EROSION_TEST_CASE_DELAY_MS");
  return v ? std::atoi(v) : 0;
}

}  // namespace

void ThreadPoolExecutor::run(const std::vector<const CaseSpec*>& cases, const OnDone& on_done) {
  std::atomic<std::size_t> next{0};
  std::mutex mu, print;
  std::condition_variable cv;
  std::deque<std::pair<std::size_t, CaseResult>> finished;
  int running = layout_.workers;
  const int delay = test_case_delay_ms();
  std::atomic<bool> abort{false};
  std::exception_ptr error;

  auto worker = [&] {
    omp_set_num_threads(layout_.threads_per_case);
    CaseObserver observer(stop_, abort, print, snapshots_, checkpoints_);
    for (;;) {
      if (stop_.load() || abort.load()) break;
      const std::size_t i = next.fetch_add(1);
      if (i >= cases.size()) break;
      if (delay > 0) std::this_thread::sleep_for(std::chrono::milliseconds(delay));
      observer.start(*cases[i]);
      CaseResult r = run_case(*cases[i], observer);
      if (stop_.load() || abort.load()) break;  // cancelled or interrupted: not a result
      std::lock_guard<std::mutex> lock(mu);
      finished.emplace_back(i, std::move(r));
      cv.notify_one();
    }
    std::lock_guard<std::mutex> lock(mu);
    --running;
    cv.notify_one();
  };

  std::vector<std::thread> threads;
  for (int w = 0; w < layout_.workers; ++w) threads.emplace_back(worker);
  for (;;) {
    std::unique_lock<std::mutex> lock(mu);
    cv.wait_for(lock, std::chrono::milliseconds(200), [&] { return !finished.empty() || running == 0; });
    while (!finished.empty()) {
      auto item = std::move(finished.front());
      finished.pop_front();
      lock.unlock();
      if (!error) {
        try {
          on_done(item.first, item.second);  // the single writer: caller's thread
        } catch (...) {  // e.g. a case file that cannot be written: stop the workers, join, rethrow
          error = std::current_exception();
          abort.store(true);
        }
      }
      lock.lock();
    }
    if (running == 0) break;
  }
  for (auto& t : threads) t.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace erosion
