#include "contact/sphere_contact.hpp"

#include <algorithm>
#include <cstdint>
#include <vector>

#include <omp.h>

#include "contact/penalty_contact.hpp"

namespace erosion {

namespace {

// A sphere's resultant and torque (six sums) over points [0, n): each chunk
// of kChunk points summed in order, then the chunks in order, so the bits do
// not depend on the thread count (an OpenMP reduction's order does; a
// resultant that changed in the last bit with the threads changed the run).
// per_point(i, sums) adds point i's terms.
template <class PerPoint>
void resultant(std::size_t n, PerPoint&& per_point, double out[6]) {
  constexpr std::size_t kChunk = 512;
  thread_local std::vector<double> partial;  // grows once, reused
  const std::size_t chunks = (n + kChunk - 1) / kChunk;
  if (partial.size() < 6 * chunks) partial.resize(6 * chunks);
  double* part = partial.data();
#pragma omp parallel for schedule(static)
  for (std::size_t c = 0; c < chunks; ++c) {
    double s[6] = {0, 0, 0, 0, 0, 0};
    const std::size_t last = std::min(n, (c + 1) * kChunk);
    for (std::size_t i = c * kChunk; i < last; ++i) per_point(i, s);
    std::copy(s, s + 6, part + 6 * c);
  }
  std::fill(out, out + 6, 0.0);
  for (std::size_t c = 0; c < chunks; ++c)
    for (int k = 0; k < 6; ++k) out[k] += part[6 * c + k];
}

}  // namespace

void reset_sphere_forces(std::vector<RigidSphere>& spheres) {
  for (auto& s : spheres) {
    s.fx = s.fy = s.fz = 0;
    s.tx = s.ty = s.tz = 0;
  }
}

void contact_spheres_particles(std::vector<RigidSphere>& spheres, sph::Particles& p, double* fcon, double spacing,
                               const ContactOptions& o, double dt, bool half_model) {
  const std::size_t n = p.n_real;
  bool any = false;
  for (const auto& s : spheres) any = any || s.active;
  if (!any) std::fill(fcon, fcon + 3 * n, 0.0);  // (else cleared point by point below, each by its own thread)
  const double thickness = o.particle_thickness_ratio * spacing;
  const double k_over_m = o.particle_stiffness / (dt * dt);
  bool first = true;
  for (auto& s : spheres) {
    if (!s.active) continue;
    const double reach = s.radius + thickness;
    double sums[6];  // -F on the points (the sphere's resultant), then its torque
    resultant(n, [&](std::size_t i, double* S) {
      if (first) fcon[3 * i] = fcon[3 * i + 1] = fcon[3 * i + 2] = 0.0;
      if (p.mat.failed[i]) return;
      const double x[3] = {p.x[i], p.y[i], p.z[i]}, v[3] = {p.vx[i], p.vy[i], p.vz[i]};
      PointContact c;
      if (!penalty_contact(s, reach, k_over_m, o.friction, dt, x, v, p.mass[i], c)) return;
      if (o.friction > 0.0) {
        S[3] += c.torque[0];
        S[4] += c.torque[1];
        S[5] += c.torque[2];
      }
      fcon[3 * i] = c.f[0]; fcon[3 * i + 1] = c.f[1]; fcon[3 * i + 2] = c.f[2];
      p.ax[i] += c.f[0] / p.mass[i];
      p.ay[i] += c.f[1] / p.mass[i];
      p.az[i] += c.f[2] / p.mass[i];
      S[0] -= c.f[0]; S[1] -= c.f[1]; S[2] -= c.f[2];
    }, sums);
    first = false;
    double F[3] = {sums[0], sums[1], sums[2]}, T[3] = {sums[3], sums[4], sums[5]};
    if (half_model) mirror_sphere_resultant(F, T);
    s.fx += F[0]; s.fy += F[1]; s.fz += F[2];
    s.tx += T[0]; s.ty += T[1]; s.tz += T[2];
  }
}

// The nodes are scanned by the mesh's parts (FeBody::for_own_nodes),
// so that their data stays with the core that kicks and drifts them; the
// few nodes in contact are then summed in node order, whatever the threads.
void contact_spheres_nodes(std::vector<RigidSphere>& spheres, fe::FeBody& mesh, const ContactOptions& o, double dt,
                           bool half_model) {
  struct Hit {
    std::int32_t node;
    double f[3], torque[3];
  };
  thread_local std::vector<std::vector<Hit>> found_here;  // one per thread of the region, reused
  thread_local std::vector<Hit> hits;
  std::vector<std::vector<Hit>>& found = found_here;  // (the caller's, inside the region too)
  const std::size_t threads = static_cast<std::size_t>(omp_get_max_threads());
  if (found.size() < threads) found.resize(threads);
  const double k_over_m = o.node_stiffness / (dt * dt);
  const std::size_t levels = mesh.node_part_levels();
  for (auto& s : spheres) {
    if (!s.active) continue;
#pragma omp parallel
    {
      std::vector<Hit>& mine = found[static_cast<std::size_t>(omp_get_thread_num())];
      mine.clear();
      for (std::size_t L = 0; L < levels; ++L)
        mesh.for_own_nodes(L, [&](std::size_t a) {
          if (mesh.live_elements[a] == 0) return;
          const double x[3] = {mesh.x[a], mesh.y[a], mesh.z[a]}, v[3] = {mesh.vx[a], mesh.vy[a], mesh.vz[a]};
          PointContact c;
          if (!penalty_contact(s, s.radius, k_over_m, o.friction, dt, x, v, mesh.mass[a], c)) return;
          mesh.fcon_x[a] += c.f[0]; mesh.fcon_y[a] += c.f[1]; mesh.fcon_z[a] += c.f[2];
          mine.push_back({static_cast<std::int32_t>(a), {c.f[0], c.f[1], c.f[2]}, {c.torque[0], c.torque[1], c.torque[2]}});
        });
    }
    hits.clear();
    for (std::size_t t = 0; t < threads; ++t) hits.insert(hits.end(), found[t].begin(), found[t].end());
    std::sort(hits.begin(), hits.end(), [](const Hit& p, const Hit& q) { return p.node < q.node; });
    double F[3] = {0, 0, 0}, T[3] = {0, 0, 0};  // -F on the nodes (the sphere's resultant), then its torque
    for (const Hit& h : hits)
      for (int d = 0; d < 3; ++d) {
        F[d] -= h.f[d];
        if (o.friction > 0.0) T[d] += h.torque[d];
      }
    if (half_model) mirror_sphere_resultant(F, T);
    s.fx += F[0]; s.fy += F[1]; s.fz += F[2];
    s.tx += T[0]; s.ty += T[1]; s.tz += T[2];
  }
}

}  // namespace erosion
