// The nested block mesher (cubes coarsening 2:1 in shells, hanging nodes)
// and the FE body's hanging-node constraints.
#include <catch2/catch.hpp>
#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "fe/fe_body.hpp"
#include "fe/hex8_kernel.hpp"
#include "fe/nested_mesh.hpp"
#include "elastic_ti64.hpp"
#include "seam_column.hpp"

using namespace erosion;
using namespace erosion::fe;

namespace {

NestedBlockSpec small_spec(bool half, bool hole) {
  NestedBlockSpec s;
  s.fine_size = 10e-6;
  s.fine_half_width = 35e-6;  // rounded up to 40 um (whole elements)
  s.fine_depth = 30e-6;        // 3 elements: the first shell ends on a multiple of 2 (60 um)
  s.half_width = 300e-6;
  s.depth = 250e-6;
  s.half_model = half;
  s.hole = hole;
  s.layers = 2;
  return s;
}

double element_volume(const HexMesh& m, std::size_t e, double* edge_min = nullptr, double* edge_max = nullptr) {
  double x[8], y[8], z[8], gx[8], gy[8], gz[8];
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  for (int a = 0; a < 8; ++a) {
    const int k = m.conn[8 * e + a];
    x[a] = m.x[k]; y[a] = m.y[k]; z[a] = m.z[k];
    const double p[3] = {x[a], y[a], z[a]};
    for (int d = 0; d < 3; ++d) { lo[d] = std::min(lo[d], p[d]); hi[d] = std::max(hi[d], p[d]); }
  }
  if (edge_min) *edge_min = std::min({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]});
  if (edge_max) *edge_max = std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]});
  return hex_volume_gradient(x, y, z, gx, gy, gz);
}

}  // namespace

TEST_CASE("Nested block: cubes fill the grown block, and every hanging node sits where its masters put it",
          "[fe][nested]") {
  for (bool half : {true, false})
    for (bool hole : {false, true}) {
      NestedBlockSizes sz;
      const HexMesh m = build_nested_block(small_spec(half, hole), &sz);
      INFO("half " << half << ", hole " << hole << ": " << m.elements() << " elements, " << m.hanging.size()
                   << " hanging nodes, " << sz.levels << " levels, block " << sz.half_width_x << " x " << sz.depth);
      CHECK(sz.zone_half_width_x == Approx(40e-6));
      CHECK(sz.zone_depth == Approx(30e-6));
      CHECK(sz.half_width_x >= 300e-6);
      CHECK(sz.depth >= 250e-6);
      CHECK(sz.levels >= 3);
      // Every element a cube (the aspect ratio the tensor grading cannot keep).
      double volume = 0, worst_aspect = 1;
      for (std::size_t e = 0; e < m.elements(); ++e) {
        double lo, hi;
        volume += element_volume(m, e, &lo, &hi);
        worst_aspect = std::max(worst_aspect, hi / lo);
      }
      CHECK(worst_aspect == Approx(1.0).epsilon(1e-9));
      const double wy = half ? sz.half_width_y : 2 * sz.half_width_y;
      const double zy = half ? sz.zone_half_width_y : 2 * sz.zone_half_width_y;
      const double expected = 2 * sz.half_width_x * wy * sz.depth - (hole ? 2 * sz.zone_half_width_x * zy * sz.zone_depth : 0);
      CHECK(volume == Approx(expected).epsilon(1e-12));
      // Hanging nodes: 2 or 4 masters, weights 1/2 or 1/4, at their weighted place; never a master themselves.
      REQUIRE(!m.hanging.empty());
      std::vector<int> is_hanging(m.nodes(), 0);
      for (std::int32_t a : m.hanging) is_hanging[a] = 1;
      for (std::size_t i = 0; i < m.hanging.size(); ++i) {
        int n = 0;
        double w = 0, p[3] = {0, 0, 0};
        for (int j = 0; j < 4; ++j) {
          const std::int32_t b = m.hanging_master[4 * i + j];
          if (b < 0) continue;
          ++n;
          w += m.hanging_weight[4 * i + j];
          CHECK(is_hanging[b] == 0);
          p[0] += m.hanging_weight[4 * i + j] * m.x[b];
          p[1] += m.hanging_weight[4 * i + j] * m.y[b];
          p[2] += m.hanging_weight[4 * i + j] * m.z[b];
        }
        const std::int32_t a = m.hanging[i];
        CHECK((n == 2 || n == 4));
        CHECK(w == Approx(1.0).epsilon(1e-15));
        CHECK(std::fabs(p[0] - m.x[a]) < 1e-18);
        CHECK(std::fabs(p[1] - m.y[a]) < 1e-18);
        CHECK(std::fabs(p[2] - m.z[a]) < 1e-18);
      }
      // The lumped masses: all of the block's, hanging nodes' counted at their masters.
      FeOptions o;
      FeBody b(elastic_ti64(), o, m);
      double mass = 0;
      for (std::size_t a = 0; a < b.nodes(); ++a)
        if (!b.is_hanging(a)) mass += b.mass[a];
      CHECK(mass == Approx(elastic_ti64().rho0 * expected).epsilon(1e-12));
      // No hanging node carries a damper.
      for (const auto& f : m.boundary_faces)
        for (std::int32_t a : f) CHECK(is_hanging[a] == 0);
    }
}

TEST_CASE("Nested block: a linear velocity field gives the same strain in every element, across the seams",
          "[verification][fe][nested]") {
  const HexMesh mesh = build_nested_block(small_spec(false, false));
  FeOptions o;
  o.dampers = false;
  FeBody b(elastic_ti64(), o, mesh);
  const double G[9] = {10, -3, 2, 4, -7, 1, 0.5, 6, 3};  // 1/s
  for (std::size_t a = 0; a < b.nodes(); ++a) {
    b.vx[a] = G[0] * b.x[a] + G[1] * b.y[a] + G[2] * b.z[a];
    b.vy[a] = G[3] * b.x[a] + G[4] * b.y[a] + G[5] * b.z[a];
    b.vz[a] = G[6] * b.x[a] + G[7] * b.y[a] + G[8] * b.z[a];
  }
  REQUIRE(b.compute_forces(1e-6, 0.0));
  double spread = 0, scale = 0;
  for (std::size_t e = 0; e < b.elements(); ++e) {
    scale = std::max({scale, std::fabs(b.mat.sxx[e]), std::fabs(b.mat.pressure[e])});
    spread = std::max({spread, std::fabs(b.mat.sxx[e] - b.mat.sxx[0]), std::fabs(b.mat.sxy[e] - b.mat.sxy[0]),
                       std::fabs(b.mat.pressure[e] - b.mat.pressure[0])});
  }
  INFO("stress scale " << scale << " Pa, spread " << spread << " Pa");
  REQUIRE(scale > 0);
  CHECK(spread < 1e-9 * scale);
}

TEST_CASE("Nested block: a uniform stress moves no node inside the block, hanging nodes and their masters included",
          "[verification][fe][nested]") {
  // Each hanging node's force goes to its masters: only then do the forces
  // of the fine and the coarse elements at a seam balance. A uniform stress
  // gives a net force only on the outer faces.
  const HexMesh mesh = build_nested_block(small_spec(true, false));
  FeOptions o;
  o.dampers = false;
  FeBody b(elastic_ti64(), o, mesh);
  for (std::size_t e = 0; e < b.elements(); ++e) {
    b.mat.sxx[e] = 3e8; b.mat.syy[e] = -1e8; b.mat.szz[e] = 2e8;
    b.mat.sxy[e] = 5e7; b.mat.syz[e] = -4e7; b.mat.szx[e] = 6e7;
    b.mat.pressure[e] = 1e8;
  }
  REQUIRE(b.compute_forces(0.0, 0.0));
  const double dt = 1e-9;
  b.kick(dt);
  double w = 0, h = 0;
  for (std::size_t a = 0; a < b.nodes(); ++a) {
    w = std::max(w, b.x[a]);
    h = std::max(h, -b.z[a]);
  }
  double worst_inside = 0, largest_outside = 0, worst_hanging_master = 0;
  std::vector<int> master(b.nodes(), 0);
  for (std::int32_t m : mesh.hanging_master)
    if (m >= 0) master[m] = 1;
  std::size_t inside = 0;
  for (std::size_t a = 0; a < b.nodes(); ++a) {
    const double speed = std::sqrt(b.vx[a] * b.vx[a] + b.vy[a] * b.vy[a] + b.vz[a] * b.vz[a]);
    const bool outer = std::fabs(std::fabs(b.x[a]) - w) < 1e-12 || std::fabs(b.y[a] - w) < 1e-12 ||
                       std::fabs(b.z[a] + h) < 1e-12 || b.z[a] == 0.0 || b.y[a] == 0.0;  // (y = 0: free in x, z)
    if (outer) {
      largest_outside = std::max(largest_outside, speed);
      continue;
    }
    if (b.is_hanging(a)) continue;  // it moves as its masters do, and some of those are on the faces
    ++inside;
    worst_inside = std::max(worst_inside, speed);
    if (master[a]) worst_hanging_master = std::max(worst_hanging_master, speed);
  }
  INFO(inside << " nodes inside; largest speed inside " << worst_inside << " m/s (at a master "
              << worst_hanging_master << "), on the outer faces " << largest_outside << " m/s");
  REQUIRE(largest_outside > 0.1);
  CHECK(worst_inside < 1e-9 * largest_outside);
}

TEST_CASE("Nested block: a free elastic block keeps its energy across the seams", "[fe][nested]") {
  // No dampers: kinetic + internal energy may only fall (hourglass and bulk
  // viscosity dissipate, both booked); a hanging node that took force or
  // mass from nowhere would make energy.
  const HexMesh mesh = build_nested_block(small_spec(false, false));
  FeOptions o;
  o.dampers = false;
  FeBody b(elastic_ti64(), o, mesh);
  double w = 0;
  for (std::size_t a = 0; a < b.nodes(); ++a) w = std::max(w, b.x[a]);
  for (std::size_t a = 0; a < b.nodes(); ++a) {  // a smooth shear and compression, the same at every node
    b.vx[a] = 0.5 * std::sin(M_PI * b.z[a] / w);
    b.vz[a] = 0.3 * std::cos(M_PI * b.x[a] / w);
  }
  const double e0 = b.kinetic_energy();
  double t = 0, dt = b.stable_dt(), dt_prev = dt, worst = 0;
  b.compute_forces(0.0, 0.0);
  for (int step = 0; step < 400; ++step) {
    b.kick(step == 0 ? 0.5 * dt : 0.5 * (dt_prev + dt));
    b.drift(dt);
    t += dt;
    REQUIRE(b.compute_forces(dt, t));
    worst = std::max(worst, b.kinetic_energy() + b.internal_energy());
    dt_prev = dt;
    dt = b.stable_dt();
  }
  const double left = b.kinetic_energy() + b.internal_energy();
  INFO("initial " << e0 << " J, largest " << worst << ", left " << left << ", hourglass " << b.energy().hourglass
                  << ", viscous " << b.energy().viscous);
  // Measured: kinetic + internal up to +0.66 % (the half step between the
  // two; a uniform conforming block of 20 um: +1.2 %), and the books close
  // within 0.07 % (uniform block: 0.29 %). Tolerances about three times that.
  CHECK(worst <= e0 * (1 + 0.02));
  CHECK(left + b.energy().hourglass + b.energy().viscous == Approx(e0).epsilon(0.002));
}


TEST_CASE("Nested block: a P pulse crossing a 2:1 seam reflects less than 1 % of its energy",
          "[verification][fe][nested]") {
  // seam_column.hpp's pulse, one step for all.
  const SeamPulse p = seam_pulse(elastic_ti64(), FeOptions{});
  REQUIRE(p.top_nodes == 9);
  REQUIRE(p.station_nodes == 9);
  REQUIRE(p.stable);
  const double R = p.reflected / p.incident;
  INFO("reflected share " << R << " (incident " << p.incident << ")");
  REQUIRE(p.incident > 0);
  CHECK(R < 0.01);  // measured 1.0e-4; without the hanging nodes' force transfer 0.34
}
