#pragma once
// A test column across a 2:1 seam of the nested mesh (tests of the seam and
// of subcycling, whose level interface lies there too).
#include <array>
#include <cstdint>
#include <initializer_list>
#include <vector>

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


}  // namespace erosion::fe
