#pragma once
// A test column across a 2:1 seam of the nested mesh (tests of the seam and
// of subcycling, whose level interface lies there too).
#include <array>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <vector>

#include "fe/fe_body.hpp"
#include "fe/hex_mesh.hpp"

namespace erosion::fe {

// A column in 1-D strain: 2 x 2 fine elements of size h across, `fine`
// deep, on top of coarse elements of 2h (one across), `coarse` deep; the
// seam's 5 fine nodes that are not coarse corners hang (4 edge midpoints
// on 2 masters, the centre on 4); dampers on the bottom face.
inline HexMesh seam_column(double h, int fine, int coarse) {
  HexMesh m;
  auto add = [&](double x, double y, double z) {
    m.x.push_back(x); m.y.push_back(y); m.z.push_back(z);
    return static_cast<std::int32_t>(m.x.size() - 1);
  };
  std::vector<std::vector<std::int32_t>> fl;  // fine layers: 3 x 3 nodes, k = 0 at the top
  for (int k = 0; k <= fine; ++k) {
    fl.emplace_back();
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 3; ++i) fl.back().push_back(add(i * h, j * h, -k * h));
  }
  auto f = [&](int k, int i, int j) { return fl[k][3 * j + i]; };
  for (int k = 0; k < fine; ++k)  // node 0-3 at the bottom (zeta = -1), 4-7 above
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 2; ++i) {
        const std::int32_t c[8] = {f(k + 1, i, j), f(k + 1, i + 1, j), f(k + 1, i + 1, j + 1), f(k + 1, i, j + 1),
                                   f(k, i, j),     f(k, i + 1, j),     f(k, i + 1, j + 1),     f(k, i, j + 1)};
        m.conn.insert(m.conn.end(), c, c + 8);
      }
  // Coarse layers: the seam's corners are the fine layer's, then 2 x 2 nodes below.
  std::vector<std::array<std::int32_t, 4>> cl;
  cl.push_back({f(fine, 0, 0), f(fine, 2, 0), f(fine, 2, 2), f(fine, 0, 2)});
  const double zs = -fine * h;
  for (int k = 1; k <= coarse; ++k) {
    const double z = zs - 2 * h * k;
    cl.push_back({add(0, 0, z), add(2 * h, 0, z), add(2 * h, 2 * h, z), add(0, 2 * h, z)});
  }
  for (int k = 0; k < coarse; ++k) {
    const auto& top = cl[k];
    const auto& bot = cl[k + 1];
    const std::int32_t c[8] = {bot[0], bot[1], bot[2], bot[3], top[0], top[1], top[2], top[3]};
    m.conn.insert(m.conn.end(), c, c + 8);
  }
  m.boundary_faces.push_back(cl.back());
  m.boundary_face_area.push_back(4 * h * h);
  m.boundary_face_axis.push_back(2);
  const auto& s = cl[0];  // seam corners: (0,0), (2,0), (2,2), (0,2)
  auto hang = [&](std::int32_t a, std::initializer_list<std::int32_t> masters) {
    m.hanging.push_back(a);
    int n = 0;
    for (std::int32_t b : masters) { m.hanging_master.push_back(b); ++n; }
    for (int j = n; j < 4; ++j) m.hanging_master.push_back(-1);
    for (int j = 0; j < 4; ++j) m.hanging_weight.push_back(j < n ? 1.0 / n : 0.0);
  };
  hang(f(fine, 1, 0), {s[0], s[1]});
  hang(f(fine, 2, 1), {s[1], s[2]});
  hang(f(fine, 1, 2), {s[3], s[2]});
  hang(f(fine, 0, 1), {s[0], s[3]});
  hang(f(fine, 1, 1), {s[0], s[1], s[2], s[3]});
  m.on_symmetry_plane.assign(m.nodes(), 0);
  return m;
}



// A P pulse down the seam column (60 fine elements of h = 10 um on 120
// coarse ones), in 1-D strain (every node held in x and y): the top is
// driven with v = -A sin^2(pi t / T) for T, 20 fine elements of travel (10
// coarse), then held. A station 30 elements down, halfway to the seam, sees
// the pulse go by, then what the seam sends back (60 elements of travel
// later); the ratio of their integrals of v^2 is the reflected share of the
// energy (the same impedance both ways).
struct SeamPulse {
  double incident = 0, reflected = 0;
  std::size_t top_nodes = 0, station_nodes = 0;
  bool stable = true;
  std::vector<std::size_t> elements_per_level;
};

inline SeamPulse seam_pulse(const MaterialModel& m, const FeOptions& o) {
  const double h = 10e-6, A = 0.5;
  FeBody b(m, o, seam_column(h, 60, 120));
  for (std::size_t a = 0; a < b.nodes(); ++a) b.fixed[a] = kNodeFixX | kNodeFixY;
  std::vector<std::size_t> top, station;
  for (std::size_t a = 0; a < b.nodes(); ++a) {
    if (b.z[a] == 0.0) top.push_back(a);
    if (std::fabs(b.z[a] + 30 * h) < 1e-3 * h) station.push_back(a);
  }
  SeamPulse out;
  out.top_nodes = top.size();
  out.station_nodes = station.size();
  const double c = std::sqrt(m.wave_modulus() / m.rho0), T = 20 * h / c;
  const double t_split = (30 + 20 + 30) * h / c;  // the pulse's tail is past, the reflection not yet back
  const double t_end = t_split + (30 + 10) * h / c;
  b.compute_forces(0.0, 0.0);
  double t = 0, dt = b.stable_dt(), dt_prev = dt;
  bool first = true;
  while (t < t_end) {
    b.kick(first ? 0.5 * dt : 0.5 * (dt_prev + dt), dt);
    first = false;
    const double th = t + 0.5 * dt;
    const double v = th < T ? -A * std::pow(std::sin(M_PI * th / T), 2) : 0.0;
    for (std::size_t a : top) { b.vz[a] = v; b.fixed[a] = kNodeFixX | kNodeFixY | kNodeFixZ; }
    b.drift(dt);
    t += dt;
    if (!b.compute_forces(dt, t)) {
      out.stable = false;
      break;
    }
    double v2 = 0;
    for (std::size_t a : station) v2 += b.vz[a] * b.vz[a];
    (t < t_split ? out.incident : out.reflected) += v2 * dt;
    dt_prev = dt;
    dt = b.stable_dt();
  }
  out.elements_per_level = b.elements_per_level();
  return out;
}

}  // namespace erosion::fe
