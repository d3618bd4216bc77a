#pragma once
// The explicit central-difference loop that steps the bodies of a target
// together, one time step for all: SPH particles (sph/sph_body.hpp), a hex8
// mesh (fe/fe_body.hpp), the tie between them (coupling/tie.hpp) and rigid
// spheres (contact/). Any of particles and mesh may be absent; a tie needs
// both. Half-step velocities, leapfrog:
//   v(n+1/2) = v(n-1/2) + (dt(n-1) + dt(n))/2 a(n),   x(n+1) = x(n) + dt(n) v(n+1/2)
// with the forces of the new positions, and the stable step of the finest
// particle or element for the next step. step() is the list of phases.
//
// It also keeps the energy ledger (integrate/energy_ledger.hpp), damps the
// target between impacts when asked (settling), and guards the run: a step
// whose state is not finite, whose energy balance drifts past a bound, whose
// time step collapses, whose fastest particle runs away, or in which failure
// reaches particles tied to the mesh is reported as unstable, with why.
#include <cstdint>
#include <string>
#include <vector>

#include "contact/rigid_sphere.hpp"
#include "contact/sphere_contact.hpp"
#include "core/phase_times.hpp"
#include "coupling/tie.hpp"
#include "fe/fe_body.hpp"
#include "integrate/energy_ledger.hpp"
#include "materials/material_model.hpp"
#include "sph/sph_body.hpp"

namespace erosion {

struct StepStatus {
  bool ok = true;
  std::string reason;  // why it went unstable
};

// What the loop steps; particles or mesh (or both) must be given.
struct LoopBodies {
  sph::SphBody* particles = nullptr;
  fe::FeBody* mesh = nullptr;
  coupling::Tie* tie = nullptr;  // ties particles to the mesh
};

struct LoopOptions {
  bool half_model = false;              // symmetry plane y = 0 (the particles' ghosts must agree)
  ContactOptions contact;
  // stability guards
  double max_energy_error = 0.1;        // |balance error| above this: unstable
  double max_speed_m_s = 0;             // 0: 20 x the fastest sphere + the wave speed
  double min_dt_ratio = 0.05;           // dt below this x the first dt: unstable (a crushed element or particle)
};

class ExplicitLoop {
 public:
  // Throws std::invalid_argument if the bodies do not fit together.
  ExplicitLoop(const MaterialModel& model, const LoopBodies& bodies, const LoopOptions& options);

  std::vector<RigidSphere>& spheres() { return spheres_; }
  const std::vector<RigidSphere>& spheres() const { return spheres_; }
  // Adds a sphere (its kinetic energy counted into the initial energy) and returns its index.
  std::size_t add_sphere(const RigidSphere& s);

  void initialize();  // after the bodies are built: lists, the forces of the start, dt
  StepStatus step();  // one explicit step
  double time() const { return time_; }
  double dt() const { return dt_; }
  long steps() const { return steps_; }
  const EnergyLedger& energy() const { return energy_; }
  void momentum(double out[3]) const;  // particles + nodes + spheres

  // Settling: after each kick the velocities of the target (the particles
  // flagged in `damped`, one per real particle, and the mesh) are scaled by
  // exp(-rate dt), mass-proportional damping that brings the target to rest
  // between impacts; the kinetic energy it removes is booked as `settling`.
  // Debris (failed or cut-off particles) is left to fly on. A rate of 0
  // switches it off.
  void set_settling(double per_s, const std::vector<std::uint8_t>& damped);
  // The active region (the case driver's, scene/active_region.hpp): the
  // particles and nodes flagged are held as they are, at rest, and drop out
  // of the step; a tied particle is held when its nodes are. Their kinetic
  // energy (what settling left) is booked as settling. A sphere that touches
  // a held particle or node makes the step unstable: the region is too small.
  void set_held(std::vector<std::uint8_t> particles, const std::vector<std::uint8_t>& nodes);
  // Checkpoint: the loop's clock, spheres, ledgers and settling, then its bodies'.
  void archive(StateArchive& a);
  double settling_kinetic_energy() const;  // of the damped particles and the mesh
  // The same over the forces of the last step: sum of (F tau)^2 / 2m, tau =
  // 1 / settling rate, the kinetic energy the out-of-balance forces would
  // give from rest within one damping time. Small only at equilibrium.
  double settling_out_of_balance_energy() const;
  // Wall time per phase of step(), since the start or the last resume.
  const PhaseTimes& phase_times() const { return phase_times_; }

 private:
  // The phases of a step, in order.
  void kick_particles_and_spheres(double k);
  void kick_nodes(double k);            // and the tied particles follow their nodes
  void settle_target();
  void drift_particles_spheres_nodes();
  void update_neighbours_particles();   // and the tie's and settling mask's indices after a reorder
  void compute_forces_particles();      // velocity gradient, material, forces
  void contact_spheres();               // particles, then nodes
  StepStatus compute_forces_elements(double dt);  // element update and forces; tied forces to the nodes
  void record_sphere_contact();
  void refresh_energy();
  double stable_dt();
  StepStatus check_stability() const;

  void renumber_particles();  // after a reorder by cell

  MaterialModel model_;
  LoopBodies b_;
  LoopOptions opt_;
  std::vector<RigidSphere> spheres_;
  double time_ = 0, dt_ = 0, dt_prev_ = 0, dt_first_ = 0;
  long steps_ = 0;
  double max_sphere_speed_ = 0;
  EnergyLedger own_energy_;   // the particles' and spheres' share
  EnergyLedger energy_;       // with the mesh's and the tie's added
  double settling_rate_ = 0;  // [1/s]
  std::vector<std::uint8_t> damped_;  // per real particle, while settling
  std::vector<std::uint8_t> scratch8_;
  PhaseTimes phase_times_;
};

}  // namespace erosion
