#pragma once
// Something else that moves in the SPH solver's explicit loop (a finite-
// element mesh, through the coupling module) and may drive some particles
// (flag kTied: their velocity is set by the body, their forces go to it).
// The solver calls it at fixed points of each step; SPH knows nothing of
// what it is.
#include <vector>

#include "sph/energy_ledger.hpp"
#include "sph/particles.hpp"
#include "sph/rigid_sphere.hpp"

namespace erosion::sph {

struct StepStatus {
  bool ok = true;
  std::string reason;  // why it went unstable
};

// Force parts on each real particle this step (3 per particle), for the
// work done on the particles a body drives.
struct ParticleForces {
  const double* viscous;
  const double* artificial_stress;
  const double* contact;
};

class AttachedBody {
 public:
  virtual ~AttachedBody() = default;
  // Kicks its velocities by k (with the forces of the last step, including
  // those of its driven particles), then sets the driven particles' velocities.
  virtual void kick(double k, Particles& p, const ParticleForces& f) = 0;
  virtual void drift(double dt) = 0;
  // Adds its contact forces to the spheres' resultants (after the particles').
  virtual void contact(std::vector<RigidSphere>& spheres, double dt) = 0;
  // Its own forces of the step; takes the forces m a of its driven particles.
  virtual StepStatus forces(double dt, double time, const Particles& p) = 0;
  virtual double stable_dt() const = 0;
  // Adds its kinetic, internal and dissipated energies (cumulative totals) to e.
  virtual void add_energy(EnergyLedger& e) const = 0;
  virtual void add_momentum(double out[3]) const = 0;
  // Its kinetic energy now, and a uniform scaling of its velocities (the
  // solver's settling damping; the solver books the energy removed).
  virtual double kinetic_energy() const = 0;
  virtual void scale_velocities(double factor) = 0;
  // (F tau)^2 / 2m over its free degrees of freedom, with the forces of the
  // last step (its driven particles' included): see FeBody.
  virtual double out_of_balance_energy(double tau) const = 0;
  // The solver reordered its particles: old particle i is now new_index[i].
  virtual void renumber_particles(const std::int32_t* new_index) = 0;
};

}  // namespace erosion::sph
