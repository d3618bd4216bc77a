#pragma once
// A hex8 finite-element body for the explicit central-difference loop:
// one-point elements with the uniform-strain gradient (hex8_kernel.hpp),
// Flanagan-Belytschko hourglass control (viscous or stiffness form), linear + quadratic bulk
// viscosity, lumped masses, the shared material point update, element
// erosion at failure, a distortion guard, and viscous dampers on the outer
// faces (Lysmer & Kuhlemeyer 1969: normal rho c_p v_n, tangential rho c_s v_t
// per unit area). It knows nothing of SPH or spheres: external forces
// (contact, ties) are added to fext by whoever owns them.
#include <cstdint>
#include <string>
#include <vector>

#include "fe/hex_mesh.hpp"
#include "core/state_archive.hpp"
#include "materials/material_model.hpp"

namespace erosion::fe {

// Flanagan & Belytschko (1981): a force against the hourglass velocity
// (viscous, LS-DYNA type 2) or against the hourglass displacement,
// accumulated from its rate (stiffness, LS-DYNA type 4).
enum class HourglassForm { viscous, stiffness };

struct FeOptions {
  HourglassForm hourglass_form = HourglassForm::viscous;
  double hourglass = 0.1;          // hourglass coefficient (LS-DYNA's QH): Q_hg (viscous) or epsilon (stiffness)
  double bulk_q1 = 1.5, bulk_q2 = 0.06;  // quadratic and linear bulk viscosity
  double cfl = 0.6;                // time-step safety factor on the element step
  double min_volume_ratio = 0.02;  // V / V0 below this: collapsing element (unstable)
  double min_length_ratio = 0.05;  // critical length / its initial value below this: crushed element (unstable)
  bool dampers = true;             // viscous dampers on the mesh's boundary faces
  int element_lanes = 0;           // elements per block of the element loop: 0 = widest the CPU runs (8 with AVX-512, 4 with AVX2), 2 = portable SSE2, 4 = at most AVX2
  // Multi-time-step mesh (subcycling): an element is updated every 2^L
  // steps of the loop, L <= this, as its stable step allows; 0: every
  // element every step (the single-step loop, bit for bit).
  int subcycle_levels = 0;
};

constexpr std::uint8_t kNodeFixX = 1, kNodeFixY = 2, kNodeFixZ = 4;

struct FeEnergy {
  double kinetic = 0, internal = 0;
  double hourglass = 0;    // work of the hourglass forces (cumulative): dissipated (viscous), stored and dissipated (stiffness)
  double viscous = 0;      // dissipated by bulk viscosity (cumulative)
  double boundary = 0;     // absorbed by the dampers (cumulative)
  double eroded = 0;       // internal energy of eroded elements (cumulative)
  double contact_work = 0; // work done on the nodes by fcontact (cumulative)
};

class FeBody {
 public:
  FeBody(const MaterialModel& model, const FeOptions& options, HexMesh mesh);

  const HexMesh& mesh() const { return mesh_; }
  std::size_t nodes() const { return mesh_.nodes(); }
  std::size_t elements() const { return mesh_.elements(); }

  // Node state (structure-of-arrays), half-step velocities.
  std::vector<double> x, y, z, vx, vy, vz;
  std::vector<double> mass;                     // lumped: elements + whatever is added (tied particles)
  std::vector<double> fext_x, fext_y, fext_z;   // external forces of this step (cleared by kick)
  std::vector<double> fcon_x, fcon_y, fcon_z;   // contact forces of this step (cleared by kick)
  std::vector<std::uint8_t> fixed;              // per-axis mask of prescribed velocity components
  std::vector<std::int32_t> live_elements;      // per node: elements not eroded that use it
  MaterialPoints mat;                           // one per element
  std::vector<std::uint8_t> alive;              // per element: 0 once eroded
  std::vector<double> element_mass;
  std::vector<std::uint8_t> held;               // per node: 1 outside the active region (set_held), at rest

  // The active region: the nodes flagged in `h` are held as they are, at
  // rest; only the elements with a node that moves are updated (an element
  // wholly held keeps its stress and stays out of the loop and the step).
  // All 0: the whole mesh moves. Returns the kinetic energy the held nodes had.
  double set_held(const std::vector<std::uint8_t>& h);
  std::size_t computed_elements() const;         // updated each step
  // Kicks that found a contact force on a held node, since the start.
  std::size_t held_contacts() const { return held_contacts_; }

  // Adds mass at a node (tied particles): a hanging node's goes to its masters too.
  void add_node_mass(std::size_t a, double m);
  bool is_hanging(std::size_t a) const { return hanging_flag_[a] != 0; }

  // The threads' share of the mesh (the parts), one per OpenMP thread:
  // subcycled, each level's nodes in equal runs of its list (index order),
  // and each moving element with the part that owns most of its nodes; the
  // single step: the nodes in equal index ranges, as its loops over all
  // nodes split them. Every loop over nodes or elements that runs each step
  // uses the parts (kick, drift, forces, the ledger, the spheres' contact),
  // so that a node's data stays in the cache of one core: where one loop
  // split the nodes by level and the next by index, that loop fetched them
  // from the other core, and the kick and the drift ran slower on two
  // threads than on one. Call inside a parallel region: the calling
  // thread's parts at level L (all parts, on any team size).
  template <class F>
  void for_own_nodes(std::size_t level, F&& f) const {
    for (std::size_t p = own_first(); p < part_threads_; p += own_stride())
      for (std::int32_t a : node_part_[level * part_threads_ + p]) f(static_cast<std::size_t>(a));
  }
  std::size_t node_part_levels() const { return part_threads_ ? node_part_.size() / part_threads_ : 0; }

  // Element forces at the current positions and half-step velocities (also
  // updates the material), then dampers. Returns false on distortion, with why().
  bool compute_forces(double dt, double time);
  // v += k (f_int + f_damp + f_ext + f_contact) / m; clears f_ext and f_contact.
  // A hanging node's force goes to its masters first, and its velocity is
  // then theirs interpolated (a linear field stays linear across the seam).
  // Subcycled, only the nodes whose level is due now are kicked, each by
  // half its last and its next step (2^L dt_next); see subcycle below.
  void kick(double k, double dt_next = 0);
  void drift(double dt);
  // From the last compute_forces: the element step with cfl applied, or the dampers' limit if smaller.
  double stable_dt() const { return stable_dt_; }
  // Subcycled: with the levels between their updates carried on to now.
  const FeEnergy& energy() const;
  // Subcycled: each node's velocity read half the last step back, on the
  // line through its last two half-step velocities (kinetic_energy_at).
  double kinetic_energy() const;
  // v *= factor at every node (the loop's settling damping books the energy).
  void scale_velocities(double factor);
  // The kinetic energy the forces of this step would give the free nodes in
  // a time tau from rest, sum over free components of (F tau)^2 / 2m: what
  // is left to move when the velocities are small but the forces are not.
  double out_of_balance_energy(double tau) const;
  double internal_energy() const;
  double eroded_mass() const { return eroded_mass_; }
  const std::string& why() const { return why_; }
  double hourglass_energy() const { return energy_.hourglass; }
  void momentum(double out[3]) const;
  // Checkpoint: the nodes, the elements and the forces the next kick reads.
  void archive(StateArchive& a);

  // Subcycling (Belytschko, Yen & Mullen 1979, nodal partition; as LS-DYNA's
  // *CONTROL_SUBCYCLE). Every 2^Lmax steps, when all levels are in step, each
  // element's stable level is the largest L with 2^L dt <= its step; a node
  // takes the smallest level of its elements (of its dampers' limit too), a
  // hanging node and its masters the smallest of theirs, and an element the
  // smallest of its nodes'. So a node's velocity is constant over each of its
  // elements' steps, and an element sees its nodes all at one time when it
  // is updated. Nodes that carry a tie or have had a contact force stay at
  // level 0; a contact or external force on a node between its steps is
  // counted (subcycle_hits) and the loop reports the step as unstable.
  bool subcycled() const { return opt_.subcycle_levels > 0; }
  void pin_finest(const std::vector<std::int32_t>& nodes);  // these nodes stay at level 0
  // Subcycled settling after a kick whose next step is dt: the nodes just
  // kicked, v *= exp(-rate 2^L dt); returns the kinetic energy removed (the
  // single-step loop scales all with scale_velocities).
  double settle(double rate, double dt);
  std::size_t subcycle_hits() const { return subcycle_hits_; }
  std::vector<std::size_t> elements_per_level() const;  // moving elements (all levels 0 when not subcycled)
  double element_updates() const { return element_updates_; }  // element updates since the start

 private:
  MaterialModel model_;
  FeOptions opt_;
  HexMesh mesh_;
  std::vector<double> corner_force_;            // 24 per element
  std::vector<double> fint_x_, fint_y_, fint_z_;
  std::vector<double> damp_c_;                  // 3 per node: damping coefficient per axis [N s/m]
  std::vector<double> fdamp_;                   // 3 per node
  std::vector<std::int32_t> node_start_, node_corner_;  // node -> (element * 8 + corner)
  std::vector<double> hg_power_, q_power_;      // per element, this step
  std::vector<std::uint8_t> hanging_flag_;       // per node: 1 when it hangs (mesh_.hanging)
  std::vector<std::int32_t> master_nodes_, master_start_, master_slot_;  // master -> its slots 4i+j of mesh_.hanging_*
  std::vector<double> hg_force_;                // 12 per element, Q_{m,i} (mode m, axis i) [N]: stiffness form; subcycled: the last force
  std::vector<double> length0_;                 // per element: initial critical length V / A_max
  std::vector<double> edge_;                    // per element: V^(1/3) of the last step (start of its root iteration)
  struct ElementFlags {  // distortion found by the element loop (shared by its threads)
    long bad = -1, crushed = -1;
    double bad_ratio = 0, crushed_ratio = 0;
  };
  // A block of up to N elements (ids[0..count)), one per lane.
  template <int N>
  void update_element_block(const std::int32_t* ids, std::size_t count, double dt, double& best_dt, int& erode_count,
                            ElementFlags& flags);
  void update_element_block_avx2(const std::int32_t* ids, std::size_t count, double dt, double& best_dt,
                                 int& erode_count, ElementFlags& flags);
  void update_element_block_avx512(const std::int32_t* ids, std::size_t count, double dt, double& best_dt,
                                   int& erode_count, ElementFlags& flags);
  void update_element_block_any(int lanes, const std::int32_t* ids, std::size_t count, double dt, double& best_dt,
                                int& erode_count, ElementFlags& flags);
  // Runs the element blocks of one level's parts at step dt; returns the smallest element step (no cfl).
  double update_level_elements(std::size_t level, double dt, int& erode_count, ElementFlags& flags);
  bool distortion(const ElementFlags& flags, double time);  // why_ from the flags; true if any
  void erode_failed(int erode_count);
  void gather_node_force(std::size_t a);  // internal + damper forces of node a
  void gather_node_forces();              // all nodes (the single step)
  void gather_level_forces(int due);      // the nodes of levels 0..due, by the parts
  bool compute_forces_subcycled(double dt, double time);
  // The nodes of one level, by the parts: each thread adds to its own
  // w_damp, w_con and held_hits (the kick region's private copies).
  void kick_level(int level, double dt_next, double& w_damp, double& w_con, std::size_t& held_hits);
  void kick_subcycled(double dt_next);
  void guard_idle_nodes(int due, std::size_t& hits);  // forces on nodes between their steps: counted, cleared
  void kick_node(std::size_t a, double k, double& w_damp, double& w_con);  // v += k F / m, the work booked
  void move_hanging_forces(int due);  // hanging nodes' forces to their masters
  void follow_masters(int due);       // hanging nodes' velocities from their masters'
  void build_master_lists();         // master_nodes_, master_start_, master_slot_ from mesh_.hanging
  void assign_levels(double dt_next);
  void refresh_level_lists();
  int due_level(long step) const;  // the levels 0..this are due at a step boundary
  double velocity_weight(std::size_t a, double t) const;  // node a's velocity at t: v_prev + w (v - v_prev)
  double kinetic_energy_at(double t) const;     // subcycled: each node's velocity read at time t
  // The node's force of this step: internal + damper + external + contact.
  void net_force(std::size_t a, double F[3]) const {
    F[0] = fint_x_[a] + fdamp_[3 * a] + fext_x[a] + fcon_x[a];
    F[1] = fint_y_[a] + fdamp_[3 * a + 1] + fext_y[a] + fcon_y[a];
    F[2] = fint_z_[a] + fdamp_[3 * a + 2] + fext_z[a] + fcon_z[a];
  }
  int lanes() const;                            // elements per block of the element loop
  void refresh_blocks();                        // blocks_ from `held`
  std::vector<std::int32_t> blocks_;            // element blocks the loop updates (all, without a region)
  std::size_t held_contacts_ = 0;
  std::vector<std::int32_t> all_elements_;      // 0..E-1 (the blocks of the single-step loop)
  // The parts (for_own_nodes): [level * part_threads_ + part].
  std::vector<std::vector<std::int32_t>> node_part_, element_part_;
  std::size_t part_threads_ = 0;
  std::vector<std::uint8_t> node_owner_;        // per node, its part
  std::vector<std::vector<std::int32_t>> master_part_, hanging_part_;  // per part: master_nodes_ and mesh_.hanging indices
  void refresh_hanging_parts();
  static std::size_t own_first();               // omp_get_thread_num()
  static std::size_t own_stride();              // omp_get_num_threads()
  void refresh_parts();                         // the parts from the level lists, for omp_get_max_threads()
  void ensure_parts();                          // refresh_parts if the thread count changed
  // Subcycling state.
  std::vector<std::uint8_t> node_level_, element_level_, pinned_, touched_;
  std::vector<std::uint8_t> stable_level_;      // scratch of assign_levels: per element, its own stable level
  std::vector<double> element_dt_;              // per element: its step at its last update (no cfl)
  std::vector<double> q_last_;                  // per element: the bulk viscosity of its last update (the trapezoid)
  std::vector<double> node_kick_time_;          // per node: the time of its last kick
  std::vector<double> node_step_prev_, node_step_next_;  // per node: its steps before and after that kick
  std::vector<double> node_v_prev_;             // 3 per node: its velocity before that kick
  std::vector<std::vector<std::int32_t>> level_elements_, level_nodes_;  // moving elements; all nodes
  std::vector<double> level_time_;              // per level: the time of its last update
  std::vector<double> level_dt_;                // per level: cfl x the smallest element step at its last update
  std::vector<double> level_damper_dt_;         // per level: the dampers' limit m / c of its nodes
  long kicks_ = 0;                              // kicks so far = the index of the present step boundary
  int last_due_ = 0;                            // the levels kicked by the last kick: 0..this
  double time_ = 0;                             // the sum of the drifts
  double last_drift_ = 0;
  std::vector<double> energy_rate_;             // per element: d(specific internal energy)/dt over its last step
  std::vector<double> level_hg_power_, level_q_power_;  // per level: the viscous powers of its last update
  double pending_hg_ = 0, pending_q_ = 0, pending_ie_ = 0;  // the levels between updates, carried on to now
  mutable FeEnergy reported_;
  std::size_t subcycle_hits_ = 0;
  double element_updates_ = 0;
  double stable_dt_ = 0;
  double damper_dt_ = 1e300;  // the dampers' own step limit (m / c at the stiffest node)
  double eroded_mass_ = 0;
  FeEnergy energy_;
  std::string why_;
};

}  // namespace erosion::fe
