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

namespace erosion {

int affinity_cores() {
  int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  cpu_set_t mask;
  if (sched_getaffinity(0, sizeof(mask), &mask) == 0) cores = std::max(1, CPU_COUNT(&mask));
  return cores;
}

int usable_cores() {
  int cores = affinity_cores();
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
