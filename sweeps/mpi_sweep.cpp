// The MPI sweep (mpi_sweep.hpp). Only rank 0's main thread and each worker
// rank's main thread call MPI (MPI_THREAD_FUNNELED); rank 0 runs its own
// cases on a second thread. Waits poll with short sleeps, never MPI's
// spinning blocking calls, so that an idle rank leaves its core to the
// others (ranks oversubscribe cores in tests and on small machines).
// The C API only: the MPI C++ bindings are deprecated and in another library.
#define OMPI_SKIP_MPICXX 1
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>
#include <omp.h>
#include <sched.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <deque>
#include <functional>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "api/run_case.hpp"
#include "sweeps/case_observer.hpp"
#include "sweeps/case_store.hpp"
#include "sweeps/executor.hpp"
#include "sweeps/mpi_sweep.hpp"
#include "sweeps/progress.hpp"
#include "sweeps/reduce.hpp"

namespace erosion {

bool mpi_available() { return true; }

namespace {

// Messages: a worker reports {kind, case index}; rank 0 answers with the next
// case index, or kNoMore.
enum Kind : int { kReady = 0, kDone = 1, kCancelled = 2, kWriteFailed = 3 };
constexpr int kTagReport = 1, kTagAssign = 2;
constexpr int kNoMore = -1;

// A worker waits for rank 0's answer (a few ms); rank 0's dispatcher waits
// for the next report (once per case, tens of seconds apart) and shares its
// core with its own case, so it wakes less often.
void nap() { std::this_thread::sleep_for(std::chrono::milliseconds(2)); }
void dispatcher_nap() { std::this_thread::sleep_for(std::chrono::milliseconds(20)); }

void wait_polling(MPI_Request& req) {
  int done = 0;
  for (;;) {
    MPI_Test(&req, &done, MPI_STATUS_IGNORE);
    if (done) return;
    nap();
  }
}

struct Session {
  Session() {
    int provided = 0;
    MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
    if (provided < MPI_THREAD_FUNNELED) throw std::runtime_error("the MPI library gives no MPI_THREAD_FUNNELED");
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    MPI_Comm_size(MPI_COMM_WORLD, &size);
  }
  ~Session() {
    MPI_Request req;  // everyone arrives before anyone finalizes, without spinning
    MPI_Ibarrier(MPI_COMM_WORLD, &req);
    wait_polling(req);
    MPI_Finalize();
  }
  int rank = 0, size = 1;
};

std::string broadcast_string(const std::string& mine) {
  int n = static_cast<int>(mine.size());
  MPI_Bcast(&n, 1, MPI_INT, 0, MPI_COMM_WORLD);
  std::string s = mine;
  s.resize(n);
  MPI_Bcast(s.data(), n, MPI_CHAR, 0, MPI_COMM_WORLD);
  return s;
}

std::string host() {
  char buf[256] = {0};
  ::gethostname(buf, sizeof buf - 1);
  return buf;
}

// The OpenMP threads of this rank's cases: its cores, shared with the ranks
// on this node that the launcher bound to the same cores (all of them when it
// did not bind, none when it bound each rank to its own).
int threads_per_rank() {
  MPI_Comm node, same_cores;
  MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, 0, MPI_INFO_NULL, &node);
  cpu_set_t mask;
  CPU_ZERO(&mask);
  sched_getaffinity(0, sizeof(mask), &mask);
  unsigned colour = 2166136261u;  // FNV-1a of the mask
  for (int c = 0; c < CPU_SETSIZE; ++c) colour = (colour ^ (CPU_ISSET(c, &mask) ? 1u : 0u)) * 16777619u;
  MPI_Comm_split(node, static_cast<int>(colour & 0x7fffffff), 0, &same_cores);
  int sharing = 1;
  MPI_Comm_size(same_cores, &sharing);
  MPI_Comm_free(&same_cores);
  MPI_Comm_free(&node);
  return std::max(1, usable_cores() / sharing);
}

// One case on this rank, stored in DIR; the kind to report.
Kind run_and_store(const SweepCase& c, const std::string& out_dir, CaseObserver& observer, int delay_ms,
                   const std::atomic<bool>& stop, const std::atomic<bool>& abort) {
  if (delay_ms > 0) std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
  observer.start(c.spec);
  const CaseResult r = run_case(c.spec, observer);
  if (stop.load() || abort.load()) return kCancelled;  // cancelled or interrupted: not a result
  try {
    write_case_file(out_dir, c, r, code_version());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return kWriteFailed;
  }
  if (r.status != CaseStatus::ok)
    std::fprintf(stderr, "case %s %s: %s\n", c.spec.id.c_str(), status_name(r.status), r.diagnostics.c_str());
  return kDone;
}

void worker_rank(const std::vector<SweepCase>& cases, const std::string& out_dir, const SnapshotOptions& snapshots,
                 const CheckpointOptions& checkpoints, const std::atomic<bool>& stop) {
  std::mutex print;
  const std::atomic<bool> abort{false};
  CaseObserver observer(stop, abort, print, snapshots, checkpoints);
  const int delay = test_case_delay_ms();
  int report[2] = {kReady, -1};
  for (;;) {
    MPI_Request req;
    MPI_Isend(report, 2, MPI_INT, 0, kTagReport, MPI_COMM_WORLD, &req);
    wait_polling(req);
    int next = kNoMore;
    MPI_Irecv(&next, 1, MPI_INT, 0, kTagAssign, MPI_COMM_WORLD, &req);
    wait_polling(req);
    if (next == kNoMore) return;
    report[0] = run_and_store(cases[next], out_dir, observer, delay, stop, abort);
    report[1] = next;
  }
}

// Rank 0: hands out the queue to the other ranks and to its own worker thread.
RunOutcome dispatch(const SweepSpec& spec, const std::string& out_dir, const RunOptions& opt, const SweepWork& w,
                    int ranks, int threads, const SnapshotOptions& snapshots, const CheckpointOptions& checkpoints,
                    const std::atomic<bool>& stop) {
  std::mutex mu, print;
  std::deque<std::size_t> queue(w.todo.begin(), w.todo.end());
  std::deque<std::pair<std::size_t, Kind>> local_done;
  std::atomic<bool> abort{false}, local_running{true};
  auto take = [&](long& index) {
    std::lock_guard<std::mutex> lock(mu);
    if (stop.load() || abort.load() || queue.empty()) return false;
    index = static_cast<long>(queue.front());
    queue.pop_front();
    return true;
  };
  auto give_back = [&](std::size_t index) {  // a rank stopped before finishing it
    std::lock_guard<std::mutex> lock(mu);
    queue.push_front(index);
  };

  if (!opt.quiet)
    std::fprintf(stderr, "%s: %zu cases, %zu to run on %d MPI ranks x %d threads (largest expected cost first)\n",
                 spec.name.c_str(), w.cases.size(), w.todo.size(), ranks, threads);
  Progress progress(w.in_shard, w.reused, opt.progress_terminal);
  for (const auto& [id, warnings] : w.reused_warnings) progress.reused_case_warned(id, warnings);
  auto stored = [&](std::size_t i) {
    std::string why;
    const auto s = read_case_file(out_dir, w.cases[i], why);
    if (s)
      progress.case_done(w.cases[i].spec.id, status_name(s->result.status), s->result.wall_time_s,
                         case_warnings(s->result));
    else
      std::fprintf(stderr, "error: case %s was reported stored but %s\n", w.cases[i].spec.id.c_str(),
                   why.empty() ? "its file is absent" : why.c_str());
    return s.has_value();
  };

  std::thread local([&] {
    omp_set_num_threads(threads);
    CaseObserver observer(stop, abort, print, snapshots, checkpoints);
    const int delay = test_case_delay_ms();
    long i = 0;
    while (take(i)) {
      const Kind k = run_and_store(w.cases[i], out_dir, observer, delay, stop, abort);
      std::lock_guard<std::mutex> lock(mu);
      local_done.emplace_back(i, k);
      if (k != kDone) break;
    }
    local_running.store(false);
  });

  bool failed_write = false;
  int remote = ranks - 1;  // worker ranks not yet told to stop
  while (remote > 0 || local_running.load() || !local_done.empty()) {
    bool busy = false;
    int flag = 0;
    MPI_Status st;
    MPI_Iprobe(MPI_ANY_SOURCE, kTagReport, MPI_COMM_WORLD, &flag, &st);
    if (flag) {
      busy = true;
      int report[2];
      MPI_Recv(report, 2, MPI_INT, st.MPI_SOURCE, kTagReport, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      if (report[0] == kDone && !stored(report[1])) failed_write = true;
      if (report[0] == kWriteFailed) failed_write = true;
      if (report[0] == kCancelled) give_back(report[1]);
      if (failed_write) abort.store(true);
      long next = kNoMore;
      if (report[0] == kCancelled || !take(next)) next = kNoMore;
      int assign = static_cast<int>(next);
      MPI_Request req;
      MPI_Isend(&assign, 1, MPI_INT, st.MPI_SOURCE, kTagAssign, MPI_COMM_WORLD, &req);
      wait_polling(req);
      if (assign == kNoMore) --remote;
    }
    std::deque<std::pair<std::size_t, Kind>> mine;
    {
      std::lock_guard<std::mutex> lock(mu);
      mine.swap(local_done);
    }
    for (const auto& [i, k] : mine) {
      busy = true;
      if (k == kDone && !stored(i)) failed_write = true;
      if (k == kWriteFailed) failed_write = true;
      if (k == kCancelled) give_back(i);
    }
    if (failed_write) abort.store(true);
    if (!busy) dispatcher_nap();
  }
  local.join();
  progress.finish();
  if (failed_write) throw std::runtime_error("a case file could not be written or read back (see above)");
  if (stop.load()) return RunOutcome::interrupted;
  if (opt.shard_count > 1) return RunOutcome::shard_done;
  return finish_sweep(spec, out_dir, w.cases);
}

}  // namespace

RunOutcome run_sweep_mpi(const SweepSpec& spec, const std::string& out_dir, const RunOptions& opt,
                         const std::atomic<bool>& stop, bool& is_rank0) {
  Session mpi;
  is_rank0 = mpi.rank == 0;
  // One build and one spec on every rank, or nothing runs.
  const std::string mine = std::string(code_version()) + " / spec " + hash_hex(spec.resolved.dump());
  const std::string root = broadcast_string(mine);
  int agree = mine == root ? 1 : 0, all_agree = 0;
  if (!agree)
    std::fprintf(stderr, "erosion: rank %d on %s runs build %s; rank 0 runs %s: every rank must run the same build "
                 "on the same spec\n", mpi.rank, host().c_str(), mine.c_str(), root.c_str());
  MPI_Allreduce(&agree, &all_agree, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
  if (!all_agree) return RunOutcome::ranks_disagree;

  const int threads = threads_per_rank();
  const SnapshotOptions snapshots{out_dir, spec.output.snapshot_interval_s};
  const CheckpointOptions checkpoints{out_dir, code_version()};
  if (mpi.rank != 0) {
    omp_set_num_threads(threads);
    MPI_Barrier(MPI_COMM_WORLD);  // rank 0 has made DIR ready
    worker_rank(expand_sweep(spec), out_dir, snapshots, checkpoints, stop);
    return RunOutcome::shard_done;
  }
  // Rank 0's errors (the folder cannot be made, a case file cannot be
  // written) must not leave the workers waiting: they are told to stop first.
  std::exception_ptr error;
  RunOutcome outcome = RunOutcome::interrupted;
  SweepWork w;
  try {
    w = prepare_sweep(spec, out_dir, opt);
  } catch (...) {
    error = std::current_exception();
  }
  MPI_Barrier(MPI_COMM_WORLD);
  if (!error) {
    try {
      outcome = dispatch(spec, out_dir, opt, w, mpi.size, threads, snapshots, checkpoints, stop);
    } catch (...) {
      error = std::current_exception();
    }
  } else {
    for (int r = 1; r < mpi.size; ++r) {  // answer each worker's first report with "no more"
      int report[2], assign = kNoMore;
      MPI_Recv(report, 2, MPI_INT, r, kTagReport, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      MPI_Send(&assign, 1, MPI_INT, r, kTagAssign, MPI_COMM_WORLD);
    }
  }
  if (error) std::rethrow_exception(error);
  return outcome;
}

}  // namespace erosion
