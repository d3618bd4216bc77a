#pragma once
// An FE body in the SPH solver's loop: the coupling of the two kernels.
//   ties     SPH particles of the layer next to the hole walls are tied to the
//            wall face they sit on: their velocity is interpolated from the
//            face's four nodes (bilinear weights N_a), their mass and their
//            force are given to the nodes with the same weights. The nodes
//            carry the lumped mass M_a + sum_i N_a m_i, so the momentum of
//            nodes and particles together changes only by external forces
//            (exactly, to round-off).
//   contact  penalty between the spheres and the nodes of live elements,
//            k = kappa M_a / dt^2, with the same Coulomb friction as the particles,
//            so that a mesh-only target works on its own.
//            kappa = 1 (the particles use 0.2 at a step half as long): with 0.2
//            the penalty layer added 13 % to the Hertz indentation of the fe
//            tier, with 1 it adds 2 % (cases/verify/fe-hertz.json).
//   energy   kinetic energy of the lumped nodes, FE internal, hourglass, bulk
//            viscosity, damper absorption, erosion, and the work of the tied
//            particles' viscous / artificial-stress / contact forces.
#include <array>
#include <vector>

#include "fe/fe_body.hpp"
#include "sph/attached_body.hpp"

namespace erosion::coupling {

class TiedFeBody : public sph::AttachedBody {
 public:
  TiedFeBody(fe::FeBody& fe, bool half_model, double contact_stiffness_factor = 1.0, double friction = 0.0);

  // Ties the particles whose centre lies within `reach` of a hole wall face
  // (inside its extent); marks them kFixAll | kTied. Returns how many.
  std::size_t tie(sph::Particles& p, double reach);
  std::size_t tied() const { return tied_.size(); }

  void kick(double k, sph::Particles& p, const sph::ParticleForces& f) override;
  void drift(double dt) override { fe_.drift(dt); }
  void contact(std::vector<sph::RigidSphere>& spheres, double dt) override;
  sph::StepStatus forces(double dt, double time, const sph::Particles& p) override;
  double stable_dt() const override { return fe_.stable_dt(); }
  void add_energy(sph::EnergyLedger& e) const override;
  void add_momentum(double out[3]) const override;
  double kinetic_energy() const override { return fe_.kinetic_energy(); }
  void scale_velocities(double factor) override;
  double out_of_balance_energy(double tau) const override { return fe_.out_of_balance_energy(tau); }
  void renumber_particles(const std::int32_t* new_index) override {
    for (auto& i : tied_) i = new_index[i];
  }

 private:
  fe::FeBody& fe_;
  bool half_;
  double kappa_, mu_;
  std::vector<std::int32_t> tied_;                  // particle indices
  std::vector<std::array<std::int32_t, 4>> tie_nodes_;
  std::vector<std::array<double, 4>> tie_weights_;
  double tied_viscous_ = 0, tied_artificial_ = 0, tied_contact_ = 0;  // cumulative work terms
};

}  // namespace erosion::coupling
