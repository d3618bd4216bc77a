#include "fe/hex_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace erosion::fe {

namespace {

// Steps from the fine zone outwards over a length: e g, e g^2, ... with the
// last one stretched (or merged) so that the sum is exactly `length`.
std::vector<double> growing_steps(double length, double fine, double growth) {
  std::vector<double> steps;
  if (length <= 1e-12 * fine) return steps;
  double step = fine, covered = 0;
  while (true) {
    step *= growth;
    if (covered + step >= length) {
      const double rest = length - covered;
      if (!steps.empty() && rest < 0.5 * step) steps.back() += rest;  // merge a sliver
      else steps.push_back(rest);
      break;
    }
    steps.push_back(step);
    covered += step;
  }
  return steps;
}

}  // namespace

std::vector<double> graded_axis(double lo, double lo_fine, double hi_fine, double hi, double fine, double growth,
                                int& first_fine, int& last_fine) {
  const int n_fine = std::max(1, static_cast<int>(std::lround((hi_fine - lo_fine) / fine)));
  const std::vector<double> below = growing_steps(lo_fine - lo, fine, growth);
  const std::vector<double> above = growing_steps(hi - hi_fine, fine, growth);
  std::vector<double> c;
  double pos = lo_fine;
  for (double s : below) pos -= s;
  c.push_back(pos);
  for (auto it = below.rbegin(); it != below.rend(); ++it) c.push_back(c.back() + *it);
  c.back() = lo_fine;
  first_fine = static_cast<int>(c.size()) - 1;
  for (int k = 1; k <= n_fine; ++k) c.push_back(lo_fine + (hi_fine - lo_fine) * k / n_fine);
  last_fine = static_cast<int>(c.size()) - 1;
  for (double s : above) c.push_back(c.back() + s);
  c.front() = lo;
  c.back() = hi;
  return c;
}

HexMesh build_graded_block(const GradedBlockSpec& s) {
  if (!(s.fine_size > 0) || !(s.half_width > 0) || !(s.depth > 0))
    throw std::invalid_argument("graded block: sizes must be positive");
  const double fy = s.fine_half_width_y > 0 ? s.fine_half_width_y : s.fine_half_width;
  if (s.fine_half_width > s.half_width * (1 + 1e-12) || fy > s.half_width * (1 + 1e-12) ||
      s.fine_depth > s.depth * (1 + 1e-12))
    throw std::invalid_argument("graded block: the fine zone must lie inside the block");
  if (!(s.growth >= 1.0)) throw std::invalid_argument("graded block: growth ratio must be >= 1");
  int fx0, fx1, fy0, fy1, fz0, fz1;
  const std::vector<double> cx =
      graded_axis(-s.half_width, -s.fine_half_width, s.fine_half_width, s.half_width, s.fine_size, s.growth, fx0, fx1);
  const std::vector<double> cy =
      s.half_model ? graded_axis(0.0, 0.0, fy, s.half_width, s.fine_size, s.growth, fy0, fy1)
                   : graded_axis(-s.half_width, -fy, fy, s.half_width, s.fine_size, s.growth, fy0, fy1);
  const std::vector<double> cz = graded_axis(-s.depth, -s.fine_depth, 0.0, 0.0, s.fine_size, s.growth, fz0, fz1);
  const int nx = static_cast<int>(cx.size()) - 1, ny = static_cast<int>(cy.size()) - 1,
            nz = static_cast<int>(cz.size()) - 1;
  auto in_hole = [&](int i, int j, int k) {
    return s.hole && i >= fx0 && i < fx1 && j >= fy0 && j < fy1 && k >= fz0 && k < fz1;
  };
  auto grid_node = [&](int i, int j, int k) { return (static_cast<long>(k) * (ny + 1) + j) * (nx + 1) + i; };

  HexMesh m;
  std::vector<std::int32_t> id(static_cast<std::size_t>(nx + 1) * (ny + 1) * (nz + 1), -1);
  auto node = [&](int i, int j, int k) {
    std::int32_t& n = id[grid_node(i, j, k)];
    if (n < 0) {
      n = static_cast<std::int32_t>(m.x.size());
      m.x.push_back(cx[i]);
      m.y.push_back(cy[j]);
      m.z.push_back(cz[k]);
    }
    return n;
  };
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        if (in_hole(i, j, k)) continue;
        const std::int32_t c[8] = {node(i, j, k),         node(i + 1, j, k),         node(i + 1, j + 1, k),
                                   node(i, j + 1, k),     node(i, j, k + 1),         node(i + 1, j, k + 1),
                                   node(i + 1, j + 1, k + 1), node(i, j + 1, k + 1)};
        m.conn.insert(m.conn.end(), c, c + 8);
        const double dx = cx[i + 1] - cx[i], dy = cy[j + 1] - cy[j], dz = cz[k + 1] - cz[k];
        auto add_boundary = [&](std::array<std::int32_t, 4> f, double area, int axis) {
          m.boundary_faces.push_back(f);
          m.boundary_face_area.push_back(area);
          m.boundary_face_axis.push_back(static_cast<std::uint8_t>(axis));
        };
        if (s.absorbing_sides) {
          if (i == 0) add_boundary({c[0], c[3], c[7], c[4]}, dy * dz, 0);
          if (i == nx - 1) add_boundary({c[1], c[2], c[6], c[5]}, dy * dz, 0);
          if (j == ny - 1) add_boundary({c[3], c[2], c[6], c[7]}, dx * dz, 1);
          if (j == 0 && !s.half_model) add_boundary({c[0], c[1], c[5], c[4]}, dx * dz, 1);
        }
        if (s.absorbing_bottom && k == 0) add_boundary({c[0], c[1], c[2], c[3]}, dx * dy, 2);
        // Walls of the hole: faces shared with a hole cell.
        auto add_hole = [&](std::array<std::int32_t, 4> f, int axis) {
          m.hole_faces.push_back(f);
          m.hole_face_axis.push_back(static_cast<std::uint8_t>(axis));
        };
        if (i + 1 < nx && in_hole(i + 1, j, k)) add_hole({c[1], c[2], c[6], c[5]}, 0);
        if (i > 0 && in_hole(i - 1, j, k)) add_hole({c[0], c[3], c[7], c[4]}, 0);
        if (j + 1 < ny && in_hole(i, j + 1, k)) add_hole({c[3], c[2], c[6], c[7]}, 1);
        if (j > 0 && in_hole(i, j - 1, k)) add_hole({c[0], c[1], c[5], c[4]}, 1);
        if (k + 1 < nz && in_hole(i, j, k + 1)) add_hole({c[4], c[5], c[6], c[7]}, 2);
      }
  m.on_symmetry_plane.assign(m.nodes(), 0);
  if (s.half_model)
    for (std::size_t a = 0; a < m.nodes(); ++a) m.on_symmetry_plane[a] = m.y[a] == 0.0;
  return m;
}

}  // namespace erosion::fe
