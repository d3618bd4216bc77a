#pragma once
// A rigid spherical erodent: translation and (with friction) rotation, with
// the contact resultant and torque of the current step and its impact history.
#include <algorithm>
#include <cmath>

namespace erosion::sph {

struct RigidSphere {
  double x = 0, y = 0, z = 0;      // centre
  double vx = 0, vy = 0, vz = 0;   // half-step velocity
  double wx = 0, wy = 0, wz = 0;   // half-step angular velocity [rad/s]
  double radius = 0, mass = 0;
  double fx = 0, fy = 0, fz = 0;   // contact force on the sphere this step
  double tx = 0, ty = 0, tz = 0;   // contact torque about the centre this step
  bool active = false;
  // history of the current impact
  bool in_contact = false, touched = false;
  double first_contact_time = -1, last_contact_time = -1, peak_force = 0, max_indentation = 0;
  double inertia() const { return 0.4 * mass * radius * radius; }
};

// Coulomb friction at a contact point of a sphere: the force on the target
// point (mass m, velocity v) that opposes its slip against the sphere's
// surface, capped by mu |f_n| and by what stops the slip in one step dt
// (stick). n is the unit normal from the centre to the point; the contact
// point is at radius R along it. Adds to f (on the point).
inline void coulomb_friction(const RigidSphere& s, double mu, double fn, const double n[3], const double v[3],
                             double m, double dt, double f[3]) {
  const double r[3] = {s.radius * n[0], s.radius * n[1], s.radius * n[2]};
  const double u[3] = {s.vx + s.wy * r[2] - s.wz * r[1], s.vy + s.wz * r[0] - s.wx * r[2],
                       s.vz + s.wx * r[1] - s.wy * r[0]};  // sphere surface velocity
  double slip[3] = {v[0] - u[0], v[1] - u[1], v[2] - u[2]};
  const double sn = slip[0] * n[0] + slip[1] * n[1] + slip[2] * n[2];
  for (int d = 0; d < 3; ++d) slip[d] -= sn * n[d];
  const double vt = std::sqrt(slip[0] * slip[0] + slip[1] * slip[1] + slip[2] * slip[2]);
  if (vt <= 0.0) return;
  const double ft = std::min(mu * std::fabs(fn), m * vt / dt);
  for (int d = 0; d < 3; ++d) f[d] -= ft * slip[d] / vt;
}

}  // namespace erosion::sph
