#pragma once
// The SPH particles of a target as a body of the explicit loop
// (integrate/explicit_loop.hpp): updated-Lagrangian SPH for solids. It
// computes the particles' forces of a step; the loop kicks and drifts them.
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
//   symmetry           mirror ghosts across y = 0
//   time step          cfl h / (c + |v|) over the intact particles
#include <cstdint>
#include <string>
#include <vector>

#include "materials/material_model.hpp"
#include "sph/fragments.hpp"
#include "sph/neighbour_list.hpp"
#include "sph/nonlocal_damage.hpp"
#include "sph/pair_sums.hpp"
#include "sph/particles.hpp"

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
  double damage_radius = 0.0;           // non-local damage averaging radius [m] (sph/nonlocal_damage.hpp); 0: local
};

// Work the kick does with each force part, summed over the particles it moves freely [J].
struct ParticleWork {
  double viscous = 0, artificial_stress = 0, contact = 0;
};

class SphBody {
 public:
  SphBody(const MaterialModel& model, const SphOptions& options);

  const SphOptions& options() const { return opt_; }
  Particles& particles() { return p_; }
  const Particles& particles() const { return p_; }
  double smoothing_length() const { return h_; }
  const NeighbourList& neighbours() const { return list_; }
  std::size_t list_builds() const { return builds_; }
  // How often the particles were reordered by cell (their indices change then; `origin` follows them).
  std::size_t reorders() const { return reorders_; }

  // After the particles are placed: state arrays, sound speeds, neighbour
  // list. True if that reordered the particles (see reordered()).
  bool initialize();
  // The neighbour list is rebuilt when a particle has moved half the skin,
  // else the ghosts follow their sources. True if the particles were
  // reordered by cell: old particle i is now new_index()[i], and its old
  // index is order()[new one].
  bool update_neighbours();
  const std::vector<std::int32_t>& new_index() const { return new_index_; }
  const std::vector<std::int32_t>& order() const { return order_; }

  // The phases of a step, in the loop's order.
  void compute_velocity_gradient();
  void store_stress();          // sigma C of the present stress (the first step's forces)
  void update_material(double dt);
  void refresh_ghosts();
  void compute_forces();        // accelerations of stress, viscosity and artificial stress
  double* contact_forces() { return fcon_.data(); }  // 3 per real particle, filled by the contact pass

  // The active region: the intact particles flagged in `held` (one per real
  // particle) are held as they are, at rest (kHeld): the passes above skip
  // them, their neighbours read their stress and position. The others move.
  // Returns the kinetic energy the held ones had (set to rest).
  double set_held(const std::vector<std::uint8_t>& held);
  std::size_t moving_count() const { return moving_.size(); }
  // Kicks that found a contact force on a held particle (the sphere touched
  // what the active region leaves out), since the start.
  std::size_t held_contacts() const { return held_contacts_; }

  // v += k a on the free components; the work of each force part over the
  // kick, with the mean of the half-step velocities (exactly the kinetic
  // energy change of central difference), skipping tied particles (their
  // body books it).
  ParticleWork kick(double k);
  void drift(double dt);
  // Scales the velocities of the particles flagged in `damped` by f and
  // returns the kinetic energy they had (tied particles scaled, not counted).
  double scale_velocities(const std::uint8_t* damped, double f);

  // cfl h / (c + |v|) over the intact particles; also records the fastest.
  double stable_dt();
  double fastest_speed() const { return fastest_; }

  double kinetic_energy() const;  // of the particles not tied to a body
  double internal_energy() const;  // sum m e
  double kinetic_energy(const std::uint8_t* mask) const;  // of the masked particles not tied
  // sum over masked, untied particles of m |a|^2 on their free components.
  double mass_acceleration_squared(const std::uint8_t* mask) const;
  void momentum(double out[3]) const;  // of the particles not tied (a tied particle's is its nodes')
  double failed_mass() const;
  // Per real particle: 1 if intact and connected (bonds shorter than 1.5
  // spacings) to the largest intact cluster, the target.
  std::vector<std::uint8_t> attached() const;
  Clusters clusters() const;  // the target and its fragments (sph/fragments.hpp)
  // Checkpoint: the particles and what the next step reads of the last one;
  // loading rebuilds the neighbour list as its last build made it (from the
  // positions of that build), so that a restored run steps bit for bit as
  // the uninterrupted one. Non-local damage is not archived (refused by the caller).
  void archive(StateArchive& a);
  // Intact mass not connected to the target.
  double detached_mass() const;
  // "; first at particle i (...)" for the first particle whose state is not finite, else "".
  std::string first_non_finite() const;
  // The forces of the last step on each real particle (3 per particle).
  const double* viscous_forces() const { return fav_.data(); }
  const double* artificial_stress_forces() const { return fas_.data(); }
  const double* contact_forces() const { return fcon_.data(); }

 private:
  void rebuild_neighbours();  // sets reordered_
  void refresh_moving();      // moving_ from the kHeld flags (after set_held, a reorder, a load)
  void rebuild_list_as_last_built();  // after a checkpoint is loaded
  void build_list();
  bool resort_by_cell(double cell);  // false if the order was already that
  double mean_pair_index_distance() const;
  void pack_kinematics(std::size_t j, double* r) const;
  void cauchy_stress(std::size_t i, double* s) const;                  // sigma = s - p I, row-major
  void store_stress_times_correction(std::size_t i, const double* s);  // P_i = sigma_i C_i

  MaterialModel model_;
  SphOptions opt_;
  Particles p_;
  NeighbourList list_;
  NonlocalDamage damage_;
  double h_ = 0, skin_ = 0, kernel_at_spacing_ = 0;
  std::size_t builds_ = 0, reorders_ = 0;
  bool reordered_ = false;                      // by the last rebuild
  double sorted_spread_ = 0;                    // mean pair index distance after the last reorder
  double fastest_ = 0;                          // set by stable_dt
  // per-step buffers (sized once)
  std::vector<double> C_;                       // 9 per particle: gradient correction
  std::vector<double> fav_, fas_, fcon_;        // 3 per particle: viscous, artificial stress, contact forces
  std::vector<double> xb_, yb_, zb_;            // positions at the last list build
  std::vector<std::int32_t> order_, new_index_;  // cell reorder: new -> old, old -> new
  std::vector<std::int32_t> moving_;            // real particles not held, in memory order
  std::size_t held_contacts_ = 0;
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
  // passes, packed (sph/pair_sums.hpp: grad_rec, force_rec).
  std::vector<double> grad_rec_, force_rec_;
};

}  // namespace erosion::sph
