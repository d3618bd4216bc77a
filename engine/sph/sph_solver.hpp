#pragma once
// Updated-Lagrangian SPH for solids with rigid spheres, one explicit central
// difference loop.
//   velocity gradient  L_i = sum_j V_j (v_j - v_i) (x) C_i grad W_ij,  C_i = M_i^-T,
//                      M_i = sum_j V_j (x_j - x_i) (x) grad W_ij (kernel-gradient
//                      correction: linear fields exactly, also at free surfaces)
//   density            continuity, rho' = -rho tr L
//   momentum           f_i = sum_j V_i V_j (sigma_i C_i + sigma_j C_j) grad W_ij, which
//                      conserves linear momentum exactly and whose power equals the
//                      stress power sum V sigma : L (Bonet & Lok, CMAME 180 (1999) 97)
//                      + Monaghan (1992) artificial viscosity
//                      + Gray, Monaghan & Swift (CMAME 190 (2001) 6641) artificial
//                        stress against the tensile instability
//   material           the shared material point update (materials/), with the damage
//                      increments optionally averaged over a fixed radius (nonlocal_damage.hpp)
//   contact            penalty between spheres and intact particles, k = kappa m / dt^2
//   symmetry           mirror ghosts across y = 0
#include <string>
#include <vector>

#include "materials/material_model.hpp"
#include "sph/attached_body.hpp"
#include "sph/energy_ledger.hpp"
#include "sph/neighbour_list.hpp"
#include "sph/nonlocal_damage.hpp"
#include "sph/pair_sums.hpp"
#include "sph/particles.hpp"
#include "sph/rigid_sphere.hpp"

namespace erosion::sph {

struct SphOptions {
  double spacing = 0;                   // lattice spacing [m]
  double smoothing_ratio = 1.2;         // h / spacing
  double cfl = 0.3;                     // time-step safety factor
  double av_alpha = 1.0, av_beta = 2.0; // Monaghan artificial viscosity
  double artificial_stress = 0.3;       // Gray et al. epsilon; 0 switches it off
  double artificial_stress_exponent = 4.0;
  double skin_ratio = 0.3;              // Verlet skin / h
  bool resort_by_cell = true;           // reorder the particles by cell when their memory order has gone bad
  bool symmetry_y = false;              // mirror ghosts across y = 0
  double contact_stiffness_factor = 0.2;  // kappa
  double contact_thickness_ratio = 0.5;   // particle contact radius / spacing
  double friction = 0.0;                  // Coulomb coefficient between spheres and target (0: frictionless)
  double damage_radius = 0.0;             // non-local damage averaging radius [m] (sph/nonlocal_damage.hpp); 0: local
  // stability guards
  double max_energy_error = 0.1;        // |balance error| above this: unstable
  double max_speed_m_s = 0;             // 0: 20 x the fastest sphere + the wave speed
  double min_dt_ratio = 0.05;           // dt below this x the first dt: unstable (a crushed element or particle)
};

class SphSolver {
 public:
  SphSolver(const MaterialModel& model, const SphOptions& options);

  Particles& particles() { return p_; }
  const Particles& particles() const { return p_; }
  std::vector<RigidSphere>& spheres() { return spheres_; }
  // Adds a sphere (counted into the initial energy) and returns its index.
  std::size_t add_sphere(const RigidSphere& s);
  // A body that shares the loop (not owned); set before initialize().
  void attach(AttachedBody* body) { body_ = body; }

  // Settling: after each kick the velocities of the target (the particles
  // flagged in `damped`, one per real particle, and the attached body) are
  // scaled by exp(-rate dt), mass-proportional damping that brings the
  // target to rest between impacts; the kinetic energy it removes is booked
  // as `settling`. Debris (failed or cut-off particles) is left to fly on.
  // A rate of 0 switches it off.
  void set_settling(double per_s, const std::vector<std::uint8_t>& damped);
  // Kinetic energy of the damped particles and the attached body.
  double settling_kinetic_energy() const;
  // The same over the forces of the last step: sum of (F tau)^2 / 2m, tau =
  // 1 / settling rate, the kinetic energy the out-of-balance forces would
  // give from rest within one damping time. Small only at equilibrium.
  double settling_out_of_balance_energy() const;
  void initialize();           // after particles are placed: lists, forces, dt
  StepStatus step();           // one explicit step
  double time() const { return time_; }
  double dt() const { return dt_; }
  long steps() const { return steps_; }
  const EnergyLedger& energy() const { return energy_; }
  const NeighbourList& neighbours() const { return list_; }
  double smoothing_length() const { return h_; }
  std::size_t list_builds() const { return builds_; }
  // How often the particles were reordered by cell (their indices change then;
  // `origin` follows them).
  std::size_t reorders() const { return reorders_; }

  double failed_mass() const;
  // Intact mass not connected (bonds shorter than 1.5 spacings) to the largest intact body.
  double detached_mass() const;
  // Per real particle: 1 if intact and connected to the target (the largest intact cluster).
  std::vector<std::uint8_t> attached() const;
  // Momentum of particles + spheres.
  void total_momentum(double out[3]) const;

 private:
  void rebuild_neighbours();
  void build_list();
  bool resort_by_cell(double cell);  // false if the order was already that
  double mean_pair_index_distance() const;
  void refresh_ghosts();
  // The first seven values of both pair-pass records: x y z V vx vy vz.
  void pack_kinematics(std::size_t j, double* r) const;
  void compute_velocity_gradient_particles();
  void update_material_particles();
  void cauchy_stress(std::size_t i, double* s) const;                  // sigma = s - p I, row-major
  void store_stress_times_correction(std::size_t i, const double* s);  // P_i = sigma_i C_i
  void compute_forces_particles();
  void compute_contact_forces();
  void record_sphere_contact();
  void refresh_energy();
  void advance_velocities(double dt_kick);
  void advance_positions();
  void settle_velocities();
  double compute_stable_dt() const;
  StepStatus check_stability() const;

  MaterialModel model_;
  SphOptions opt_;
  Particles p_;
  std::vector<RigidSphere> spheres_;
  NeighbourList list_;
  NonlocalDamage damage_;
  double h_ = 0, skin_ = 0, kernel_at_spacing_ = 0;
  double time_ = 0, dt_ = 0, dt_prev_ = 0, dt_first_ = 0;
  long steps_ = 0;
  std::size_t builds_ = 0, reorders_ = 0;
  double sorted_spread_ = 0;                    // mean pair index distance after the last reorder
  EnergyLedger own_energy_;                     // the particles' and spheres' share
  EnergyLedger energy_;                         // with the attached body's added
  AttachedBody* body_ = nullptr;
  // per-step buffers (sized once)
  std::vector<double> C_;                       // 9 per particle: gradient correction
  std::vector<double> fav_, fas_, fcon_;        // 3 per particle: viscous, artificial stress, contact forces
  std::vector<double> xb_, yb_, zb_;            // positions at the last list build
  std::vector<std::int32_t> order_, new_index_;  // cell reorder: new -> old, old -> new
  std::vector<double> scratch_;
  std::vector<std::uint8_t> scratch8_;
  std::vector<std::int32_t> scratch32_;
  // Pairs inside the support this step, compacted at the front of each
  // particle's candidate range: shared by the gradient and force passes.
  std::vector<std::int32_t> pair_j_;
  std::vector<double> pair_w_;                  // W'(r)/r
  std::vector<double> pair_as_;                 // (W(r)/W(spacing))^n for the artificial stress
  std::vector<std::size_t> pair_end_;           // padded to whole lanes (sph/pair_sums.hpp)
  std::size_t pair_begin(std::size_t i) const { return list_.begin(i) + (kPairLanes - 1) * i; }
  // Per particle (real and ghosts), what its neighbours read in the two pair
  // passes, packed: x y z V vx vy vz intact | x y z V vx vy vz m c rho P[9] R[6].
  std::vector<double> grad_rec_, force_rec_;
  double max_sphere_speed_ = 0;
  double settling_rate_ = 0;                    // [1/s]
  std::vector<std::uint8_t> damped_;            // per real particle, while settling
  mutable double fastest_particle_ = 0;         // set by compute_stable_dt
};

}  // namespace erosion::sph
