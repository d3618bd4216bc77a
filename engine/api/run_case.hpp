#pragma once
// The engine's public face: one case in, one result out. Reentrant: depends
// only on its arguments, so many cases run at once in one process.
#include "api/case_result.hpp"
#include "api/case_spec.hpp"
#include "api/snapshot.hpp"
#include "core/state_archive.hpp"

#include <string>

namespace erosion {

class Observer {
 public:
  virtual ~Observer() = default;
  virtual bool cancelled() const { return false; }  // polled during a run
  virtual void note(const std::string&) {}          // a line for the user (model size before a long run)
  // Snapshots of the discretised tiers: every interval (s) of simulated time,
  // and at the start and end; 0: none.
  virtual double snapshot_interval_s() const { return 0; }
  virtual void snapshot(const Snapshot&) {}
  // Per-impact checkpoints (discretised tiers, random aim points): after each
  // impact the run hands its whole state to save_checkpoint; before the first
  // it asks load_checkpoint for the state after impact k of this case's
  // history (the same case, or the same with fewer impacts), and goes on from
  // there. A checkpoint whose model differs is not used (a note says why).
  virtual bool wants_checkpoints() const { return false; }
  virtual void save_checkpoint(const StateArchive&) {}
  virtual bool load_checkpoint(StateArchive&) { return false; }
};

CaseResult run_case(const CaseSpec& spec, Observer& observer);

// The scene the builder would make for a case of the fe or sph-fe tier, in
// one line (zone, block, times, and the ODE estimate they come from),
// without running it. Throws std::runtime_error when it cannot be planned.
std::string plan_summary(const CaseSpec& spec);

// What a case is expected to cost, in particle-steps, to run the largest
// first (a sweep's makespan is then set by its largest case, not by the
// last one started): for the discretised tiers the planned zone's lattice
// points times the planned run's steps (spacing / P-wave speed); the mesh
// around the zone grows with it. The memoryless tiers cost 1. A case that
// cannot be planned costs 0 (it fails at once).
double expected_cost(const CaseSpec& spec);

}  // namespace erosion
