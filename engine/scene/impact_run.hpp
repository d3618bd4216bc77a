#pragma once
// The case driver of the discretised tiers (sph, fe, sph-fe): N rigid
// spheres hit a target one after another. As named steps:
//   plan_scene        size the zone and the block (scene/scene_plan.hpp)
//   build_model       particles, mesh, tie and the explicit loop (scene/target_model.hpp)
//   launch_sphere     the next sphere, aimed at its aim point, starting just clear
//                     of the current surface on its path (no free flight)
//   run_to_separation until the sphere in flight has left contact; measures the impact
//   settle            damps the target to rest (in place of a long free flight)
//   run_to_end_rule   after the last impact, to end_time_factor x its first contact
//                     (a patch: end_time_factor contact times after it)
//   measure_end       crater, profiles and residual stress of the settled target
// run() calls them in that order; each step can be driven alone (tests).
// With checkpoints (api/run_case.hpp) the state at the separation of every
// impact is saved, and a run that finds one goes on from it: settle and
// the next launch, or the end rule after the last impact.
// A step that returns false has ended the case: result() says why.
#include <chrono>
#include <cstdint>
#include <utility>
#include <vector>

#include "api/case_result.hpp"
#include "api/case_spec.hpp"
#include "api/run_case.hpp"
#include "scene/case_outputs.hpp"
#include "scene/scene_plan.hpp"
#include "scene/target_model.hpp"

namespace erosion {

class ImpactRun {
 public:
  ImpactRun(const CaseSpec& spec, Observer& observer);

  bool plan_scene();
  bool build_model();
  void launch_sphere();        // and, with an active region, holds what lies outside its box
  bool run_to_separation();
  bool settle();
  bool run_to_end_rule();
  void measure_end();
  CaseResult run();

  std::size_t impacts_done() const { return impacts_done_; }
  std::size_t impact_count() const { return offsets_.size(); }
  const ScenePlan& plan() const { return plan_; }
  const TargetModel& model() const { return model_; }
  ExplicitLoop& loop() { return *model_.loop; }
  const CaseResult& result() const { return r_; }

 private:
  void start();               // after the first launch: initialise the loop, announce the model
  void start_bounds();        // the run's bounds and settling rates (start, and after a restore)
  bool checkpoints_on() const;
  void save_checkpoint();
  bool restore_checkpoint();  // true: the state of impact impacts_done_ is loaded
  void archive(StateArchive& a);
  bool advance();             // one step with its records; false if unstable or cancelled
  bool within_bounds();       // false if the sphere in flight is embedded or the run is past its time bound
  void note_last_contact();   // the end rule's reference: first contact of the last sphere
  bool departed() const;      // the sphere in flight has left contact
  void measure_impact();
  void begin_settling();
  bool settled();             // true (and damping off) once at rest or at the bound
  void record_energy();
  void take_snapshot();
  void hold_outside_active_region();  // the box of the sphere in flight (scene/active_region.hpp)
  TargetView view(const std::vector<std::uint8_t>& on_target) const;
  double lost_mass() const;   // failed particles + eroded elements, the whole target
  std::vector<std::uint8_t> on_target() const;

  const CaseSpec& spec_;
  Observer& observer_;
  std::chrono::steady_clock::time_point start_;
  CaseResult r_;
  ScenePlan plan_;
  TargetModel model_;
  std::vector<std::pair<double, double>> offsets_;  // aim points
  bool half_ = true;
  double scale_ = 2.0;             // whole target / modelled part
  std::size_t current_ = 0;        // sphere in flight (or the last one)
  std::size_t impacts_done_ = 0;
  bool started_ = false;
  // times and bounds
  double t_contact_scale_ = 0;     // 10 R / V
  double t_max_ = 0;
  double t_last_contact_ = -1;
  double worst_error_ = 0;
  double peak_mesh_internal_ = 0;  // the mesh's internal energy, largest sample (hourglass check)
  double prev_lost_ = 0;
  long long sample_every_ = 1;
  double snapshot_dt_ = 0, next_snapshot_ = 0;
  int snapshots_ = 0;
  // settling
  double settle_rate_ = 0, settle_energy_ = 0, settle_bound_ = 0;
  bool settling_ = false;
  double settle_start_ = 0, settled_time_ = 0, settle_unfinished_ke_ = -1;
  int settles_ = 0;
  double wall_before_ = 0;         // wall time of the run before a restore
  bool floor_reached_ = false;     // the crater reached the bottom of the deformable model (noted once)
  double moving_fraction_sum_ = 0; // active region: the share of particles + elements stepped, summed over impacts
  int regions_ = 0;
};

// The whole case (ImpactRun::run).
CaseResult run_discrete_impacts(const CaseSpec& spec, Observer& observer);

}  // namespace erosion
