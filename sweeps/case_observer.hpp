#pragma once
// What the sweep layer hands the engine while a case runs: cancellation (a
// signal, or the sweep tearing down), its notes on stderr, ParaView
// snapshots and per-impact checkpoints in the sweep's folder. One per
// worker (thread or MPI rank), reused from case to case.
#include <atomic>
#include <memory>
#include <mutex>
#include <string>

#include "api/run_case.hpp"

namespace erosion {

class SnapshotWriter;

// ParaView snapshots, written by the worker that runs the case (snapshot_writer.hpp).
struct SnapshotOptions {
  std::string dir;        // the sweep's output directory
  double interval_s = 0;  // 0: none
};

// Per-impact checkpoints of the long cases, in DIR/checkpoints/ (checkpoint_store.hpp).
struct CheckpointOptions {
  std::string dir;           // the sweep's output directory; empty: none
  std::string code_version;  // a checkpoint of another version is not used
};

class CaseObserver : public Observer {
 public:
  // The case is cancelled once `stop` or `abort` is set; notes are printed under `print`.
  CaseObserver(const std::atomic<bool>& stop, const std::atomic<bool>& abort, std::mutex& print,
               const SnapshotOptions& snapshots, const CheckpointOptions& checkpoints);
  ~CaseObserver() override;
  void start(const CaseSpec& c);  // before each case

  bool cancelled() const override { return stop_.load() || abort_.load(); }
  void note(const std::string& line) override;
  double snapshot_interval_s() const override { return snapshots_.interval_s; }
  void snapshot(const Snapshot& s) override;
  bool wants_checkpoints() const override { return !checkpoints_.dir.empty() && !history_.empty(); }
  void save_checkpoint(const StateArchive& a) override;
  bool load_checkpoint(StateArchive& a) override;

 private:
  const std::atomic<bool>& stop_;
  const std::atomic<bool>& abort_;
  std::mutex& print_;
  const SnapshotOptions& snapshots_;
  const CheckpointOptions& checkpoints_;
  std::string id_, history_;
  std::unique_ptr<SnapshotWriter> writer_;
};

// Test hook: EROSION_TEST_CASE_DELAY_MS slows every case (ms before it
// starts), so that tests can interrupt a sweep part-way through. 0 when unset.
int test_case_delay_ms();

}  // namespace erosion
