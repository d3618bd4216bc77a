#include "coupling/tied_fe_body.hpp"

#include <algorithm>
#include <cmath>

namespace erosion::coupling {

TiedFeBody::TiedFeBody(fe::FeBody& fe, bool half_model, double contact_stiffness_factor, double friction)
    : fe_(fe), half_(half_model), kappa_(contact_stiffness_factor), mu_(friction) {}

std::size_t TiedFeBody::tie(sph::Particles& p, double reach) {
  const fe::HexMesh& m = fe_.mesh();
  const double* X[3] = {fe_.x.data(), fe_.y.data(), fe_.z.data()};
  for (std::size_t i = 0; i < p.n_real; ++i) {
    const double q[3] = {p.x[i], p.y[i], p.z[i]};
    double best = reach;
    long best_face = -1;
    std::array<double, 4> best_w{};
    for (std::size_t f = 0; f < m.hole_faces.size(); ++f) {
      const int axis = m.hole_face_axis[f], u = (axis + 1) % 3, v = (axis + 2) % 3;
      const auto& nodes = m.hole_faces[f];
      const double plane = X[axis][nodes[0]];
      const double dist = std::fabs(q[axis] - plane);
      if (dist >= best) continue;
      double ulo = 1e300, uhi = -1e300, vlo = 1e300, vhi = -1e300;
      for (std::int32_t a : nodes) {
        ulo = std::min(ulo, X[u][a]); uhi = std::max(uhi, X[u][a]);
        vlo = std::min(vlo, X[v][a]); vhi = std::max(vhi, X[v][a]);
      }
      const double tol = 1e-9 * (uhi - ulo);
      if (q[u] < ulo - tol || q[u] > uhi + tol || q[v] < vlo - tol || q[v] > vhi + tol) continue;
      // Bilinear weights on the axis-aligned face.
      std::array<double, 4> w;
      for (int k = 0; k < 4; ++k) {
        const std::int32_t a = nodes[k];
        w[k] = std::max(0.0, 1.0 - std::fabs(q[u] - X[u][a]) / (uhi - ulo)) *
               std::max(0.0, 1.0 - std::fabs(q[v] - X[v][a]) / (vhi - vlo));
      }
      best = dist;
      best_face = static_cast<long>(f);
      best_w = w;
    }
    if (best_face < 0) continue;
    const auto& nodes = m.hole_faces[best_face];
    tied_.push_back(static_cast<std::int32_t>(i));
    tie_nodes_.push_back(nodes);
    tie_weights_.push_back(best_w);
    p.fixed[i] = sph::kFixAll | sph::kTied;
    p.vx[i] = p.vy[i] = p.vz[i] = 0;
    for (int k = 0; k < 4; ++k) {
      fe_.mass[nodes[k]] += best_w[k] * p.mass[i];
      p.vx[i] += best_w[k] * fe_.vx[nodes[k]];
      p.vy[i] += best_w[k] * fe_.vy[nodes[k]];
      p.vz[i] += best_w[k] * fe_.vz[nodes[k]];
    }
  }
  return tied_.size();
}

void TiedFeBody::kick(double k, sph::Particles& p, const sph::ParticleForces& f) {
  fe_.kick(k);
  double w_av = 0, w_as = 0, w_con = 0;
  const std::size_t nt = tied_.size();
#pragma omp parallel for schedule(static) reduction(+ : w_av, w_as, w_con)
  for (std::size_t t = 0; t < nt; ++t) {
    const std::int32_t i = tied_[t];
    double v[3] = {0, 0, 0};
    for (int c = 0; c < 4; ++c) {
      const std::int32_t a = tie_nodes_[t][c];
      const double w = tie_weights_[t][c];
      v[0] += w * fe_.vx[a]; v[1] += w * fe_.vy[a]; v[2] += w * fe_.vz[a];
    }
    const double mean[3] = {0.5 * (p.vx[i] + v[0]), 0.5 * (p.vy[i] + v[1]), 0.5 * (p.vz[i] + v[2])};
    auto work = [&](const double* g) { return k * (g[3 * i] * mean[0] + g[3 * i + 1] * mean[1] + g[3 * i + 2] * mean[2]); };
    w_av += work(f.viscous);
    w_as += work(f.artificial_stress);
    w_con += work(f.contact);
    p.vx[i] = v[0]; p.vy[i] = v[1]; p.vz[i] = v[2];
  }
  tied_viscous_ -= w_av;
  tied_artificial_ -= w_as;
  tied_contact_ -= w_con;
}

void TiedFeBody::contact(std::vector<sph::RigidSphere>& spheres, double dt) {
  const std::size_t n = fe_.nodes();
  const double k_over_m = kappa_ / (dt * dt);
  for (auto& s : spheres) {
    if (!s.active) continue;
    const double r2 = s.radius * s.radius;
    double Fx = 0, Fy = 0, Fz = 0, Tx = 0, Ty = 0, Tz = 0;
#pragma omp parallel for schedule(static) reduction(+ : Fx, Fy, Fz, Tx, Ty, Tz)
    for (std::size_t a = 0; a < n; ++a) {
      if (fe_.live_elements[a] == 0) continue;  // eroding contact: nodes of removed elements drop out
      const double dx = fe_.x[a] - s.x, dy = fe_.y[a] - s.y, dz = fe_.z[a] - s.z;
      const double d2 = dx * dx + dy * dy + dz * dz;
      if (d2 >= r2) continue;
      const double d = std::max(std::sqrt(d2), 1e-30);
      const double fn = k_over_m * fe_.mass[a] * (s.radius - d);
      const double nrm[3] = {dx / d, dy / d, dz / d};
      double f[3] = {fn * nrm[0], fn * nrm[1], fn * nrm[2]};  // on the node
      if (mu_ > 0.0) {
        const double v[3] = {fe_.vx[a], fe_.vy[a], fe_.vz[a]};
        sph::coulomb_friction(s, mu_, fn, nrm, v, fe_.mass[a], dt, f);
        const double r[3] = {s.radius * nrm[0], s.radius * nrm[1], s.radius * nrm[2]};
        Tx -= r[1] * f[2] - r[2] * f[1];
        Ty -= r[2] * f[0] - r[0] * f[2];
        Tz -= r[0] * f[1] - r[1] * f[0];
      }
      fe_.fcon_x[a] += f[0]; fe_.fcon_y[a] += f[1]; fe_.fcon_z[a] += f[2];
      Fx -= f[0]; Fy -= f[1]; Fz -= f[2];
    }
    if (half_) {  // the mirror half of the target pushes too
      Fx *= 2.0; Fy = 0.0; Fz *= 2.0;
      Tx = 0.0; Ty *= 2.0; Tz = 0.0;
    }
    s.fx += Fx; s.fy += Fy; s.fz += Fz;
    s.tx += Tx; s.ty += Ty; s.tz += Tz;
  }
}

sph::StepStatus TiedFeBody::forces(double dt, double time, const sph::Particles& p) {
  sph::StepStatus st;
  if (!fe_.compute_forces(dt, time)) {
    st.ok = false;
    st.reason = "FE distortion: " + fe_.why();
    return st;
  }
  // The tied particles' forces (stress, viscosity, artificial stress, contact) go to the face nodes.
  for (std::size_t t = 0; t < tied_.size(); ++t) {
    const std::int32_t i = tied_[t];
    const double fx = p.mass[i] * p.ax[i], fy = p.mass[i] * p.ay[i], fz = p.mass[i] * p.az[i];
    for (int c = 0; c < 4; ++c) {
      const std::int32_t a = tie_nodes_[t][c];
      const double w = tie_weights_[t][c];
      fe_.fext_x[a] += w * fx; fe_.fext_y[a] += w * fy; fe_.fext_z[a] += w * fz;
    }
  }
  return st;
}

void TiedFeBody::add_energy(sph::EnergyLedger& e) const {
  const fe::FeEnergy& f = fe_.energy();
  e.kinetic_target += fe_.kinetic_energy();
  e.internal += fe_.internal_energy();
  e.hourglass += f.hourglass;
  e.viscous += f.viscous + tied_viscous_;
  e.artificial_stress += tied_artificial_;
  e.boundary += f.boundary;
  e.eroded += f.eroded;
  e.contact += tied_contact_ - f.contact_work;
}

void TiedFeBody::scale_velocities(double factor) {
  // Node velocities only: the tied particles follow at the next kick (the
  // solver scales their stored velocities alike, which is the same value).
  for (std::size_t a = 0; a < fe_.nodes(); ++a) {
    fe_.vx[a] *= factor;
    fe_.vy[a] *= factor;
    fe_.vz[a] *= factor;
  }
}

void TiedFeBody::add_momentum(double out[3]) const {
  double m[3];
  fe_.momentum(m);  // lumped masses include the tied particles
  for (int d = 0; d < 3; ++d) out[d] += m[d];
}

}  // namespace erosion::coupling
