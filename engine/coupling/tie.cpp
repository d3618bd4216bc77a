#include "coupling/tie.hpp"

#include <algorithm>
#include <cmath>

namespace erosion::coupling {

std::size_t Tie::tie(sph::Particles& p, double reach) {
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
      fe_.add_node_mass(nodes[k], best_w[k] * p.mass[i]);
      p.vx[i] += best_w[k] * fe_.vx[nodes[k]];
      p.vy[i] += best_w[k] * fe_.vy[nodes[k]];
      p.vz[i] += best_w[k] * fe_.vz[nodes[k]];
    }
  }
  return tied_.size();
}

void Tie::follow_nodes(double k, sph::Particles& p, const double* viscous, const double* artificial_stress,
                       const double* contact) {
  double w_av = 0, w_as = 0, w_con = 0;
  const std::size_t nt = tied_.size();
#pragma omp parallel for schedule(static) reduction(+ : w_av, w_as, w_con)
  for (std::size_t t = 0; t < nt; ++t) {
    const std::int32_t i = tied_[t];
    if (p.fixed[i] & sph::kHeld) continue;  // at rest with its held nodes (hold_with_nodes)
    double v[3] = {0, 0, 0};
    for (int c = 0; c < 4; ++c) {
      const std::int32_t a = tie_nodes_[t][c];
      const double w = tie_weights_[t][c];
      v[0] += w * fe_.vx[a]; v[1] += w * fe_.vy[a]; v[2] += w * fe_.vz[a];
    }
    const double mean[3] = {0.5 * (p.vx[i] + v[0]), 0.5 * (p.vy[i] + v[1]), 0.5 * (p.vz[i] + v[2])};
    auto work = [&](const double* g) { return k * (g[3 * i] * mean[0] + g[3 * i + 1] * mean[1] + g[3 * i + 2] * mean[2]); };
    w_av += work(viscous);
    w_as += work(artificial_stress);
    w_con += work(contact);
    p.vx[i] = v[0]; p.vy[i] = v[1]; p.vz[i] = v[2];
  }
  work_.viscous -= w_av;
  work_.artificial_stress -= w_as;
  work_.contact -= w_con;
}

void Tie::transfer_forces(const sph::Particles& p) {
  for (std::size_t t = 0; t < tied_.size(); ++t) {
    const std::int32_t i = tied_[t];
    const double fx = p.mass[i] * p.ax[i], fy = p.mass[i] * p.ay[i], fz = p.mass[i] * p.az[i];
    for (int c = 0; c < 4; ++c) {
      const std::int32_t a = tie_nodes_[t][c];
      const double w = tie_weights_[t][c];
      fe_.fext_x[a] += w * fx; fe_.fext_y[a] += w * fy; fe_.fext_z[a] += w * fz;
    }
  }
}

void Tie::hold_with_nodes(std::vector<std::uint8_t>& held_particles) const {
  for (std::size_t t = 0; t < tied_.size(); ++t) {
    bool all = true;
    for (int c = 0; c < 4; ++c) all = all && fe_.held[tie_nodes_[t][c]];
    held_particles.at(tied_[t]) = all;
  }
}

std::vector<std::int32_t> Tie::nodes() const {
  std::vector<std::int32_t> out;
  for (const auto& face : tie_nodes_) out.insert(out.end(), face.begin(), face.end());
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace erosion::coupling
