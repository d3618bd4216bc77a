#pragma once
// The coupling of the two kernels: SPH particles of the layer next to the
// hole walls of the mesh are tied to the wall face they sit on. A tied
// particle's velocity is interpolated from the face's four nodes (bilinear
// weights N_a); its mass and its force are given to the nodes with the same
// weights. The nodes carry the lumped mass M_a + sum_i N_a m_i, so the
// momentum of nodes and particles together changes only by external forces
// (exactly, to round-off). The explicit loop calls it at two points of a
// step: after the nodes' kick (velocities to the particles) and after both
// bodies' forces (particle forces to the nodes).
#include <array>
#include <cstdint>
#include <vector>

#include "core/state_archive.hpp"
#include "fe/fe_body.hpp"
#include "sph/particles.hpp"

namespace erosion::coupling {

// What the tied particles' own forces did over the kicks [J], cumulative:
// the work that moved into the mesh's nodes with them.
struct TiedWork {
  double viscous = 0, artificial_stress = 0, contact = 0;
};

class Tie {
 public:
  explicit Tie(fe::FeBody& mesh) : fe_(mesh) {}

  // Ties the particles whose centre lies within `reach` of a hole wall face
  // (inside its extent); marks them kFixAll | kTied. Returns how many.
  std::size_t tie(sph::Particles& p, double reach);
  std::size_t tied() const { return tied_.size(); }
  std::vector<std::int32_t> nodes() const;  // the mesh nodes that carry tied particles

  // After the nodes' kick by k: each tied particle takes its nodes' velocity;
  // the work its own forces (3 per real particle) did over the kick is booked.
  void follow_nodes(double k, sph::Particles& p, const double* viscous, const double* artificial_stress,
                    const double* contact);
  // The tied particles' forces m a (stress, viscosity, artificial stress, contact) onto the face nodes.
  // (A held particle's is the one it had when it was held.)
  void transfer_forces(const sph::Particles& p);
  // The active region: a tied particle is held when all its nodes are (fe_.held), else it moves.
  void hold_with_nodes(std::vector<std::uint8_t>& held_particles) const;
  // The particles were reordered: old particle i is now new_index[i].
  void renumber(const std::int32_t* new_index) {
    for (auto& i : tied_) i = new_index[i];
  }
  // The work terms with the sign of the ledger (energy taken out of the system is positive).
  const TiedWork& work() const { return work_; }
  void archive(StateArchive& a) {  // the tied particles' indices (reorders renumber them) and the work
    a.scope("tie");
    a.field("tied", tied_);
    a.field("work_viscous", work_.viscous);
    a.field("work_artificial_stress", work_.artificial_stress);
    a.field("work_contact", work_.contact);
    a.scope("");
  }

 private:
  fe::FeBody& fe_;
  std::vector<std::int32_t> tied_;                  // particle indices
  std::vector<std::array<std::int32_t, 4>> tie_nodes_;
  std::vector<std::array<double, 4>> tie_weights_;
  TiedWork work_;
};

}  // namespace erosion::coupling
