#pragma once
// Runs a list of cases and hands each result back on the calling thread, in
// completion order: the thread pool of one process. (Across processes, MPI
// ranks run cases and store them themselves: mpi_sweep.hpp.)
#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "api/case_result.hpp"
#include "api/case_spec.hpp"
#include "sweeps/case_observer.hpp"

namespace erosion {

class Executor {
 public:
  virtual ~Executor() = default;
  using OnDone = std::function<void(std::size_t index, const CaseResult& result)>;
  // Runs cases[i] for every i; on_done is called on the caller's thread. If
  // on_done throws, no further case starts or is handed back, running ones are
  // cancelled, and run rethrows once every worker has stopped.
  virtual void run(const std::vector<const CaseSpec*>& cases, const OnDone& on_done) = 0;
};

struct PoolLayout {
  int workers = 1;           // cases at once
  int threads_per_case = 1;  // OpenMP threads inside each case
};
// Divides `cores` between cases and threads so that workers * threads <= cores.
PoolLayout plan_pool(int cores, int requested_jobs, std::size_t case_count);
// The cores this process may run on: its CPU affinity mask (taskset, a cgroup
// cpuset, an MPI launcher's binding), not the machine's count, so a pinned
// study does not oversubscribe.
int affinity_cores();
// The cores this process may use: its CPU affinity, capped by EROSION_CORES if set.
int usable_cores();

class ThreadPoolExecutor : public Executor {
 public:
  // `stop` is polled: once set, no new case starts and running ones are cancelled.
  ThreadPoolExecutor(PoolLayout layout, const std::atomic<bool>& stop, SnapshotOptions snapshots = {},
                     CheckpointOptions checkpoints = {})
      : layout_(layout), stop_(stop), snapshots_(std::move(snapshots)), checkpoints_(std::move(checkpoints)) {}
  void run(const std::vector<const CaseSpec*>& cases, const OnDone& on_done) override;

 private:
  PoolLayout layout_;
  const std::atomic<bool>& stop_;
  SnapshotOptions snapshots_;
  CheckpointOptions checkpoints_;
};

}  // namespace erosion
