// Crater depth (scene/case_outputs.hpp) on hand-built surfaces: a half model
// read with its mirror must give what the full model gives.
#include <catch2/catch.hpp>
#include <cstdint>
#include <vector>

#include "scene/case_outputs.hpp"

using namespace erosion;

namespace {

constexpr double kS = 2e-5;  // spacing

// One layer of particles at cell centres x, y = (k + 1/2) s for |x|, |y| < 10 s, y >= 0 only
// when half; tops at z + s/2 = 0 except the groove |y| < groove_half_width (depth `depth`)
// and, optionally, a pit in the column at y = s/2, x = s/2 (depth `pit`).
struct Surface {
  sph::Particles p;
  std::vector<std::uint8_t> attached;
};

Surface surface(bool half, double groove_half_width, double depth, double pit = 0) {
  Surface s;
  std::vector<double> x, y, z;
  for (int i = -10; i < 10; ++i)
    for (int j = half ? 0 : -10; j < 10; ++j) {
      const double px = (i + 0.5) * kS, py = (j + 0.5) * kS;
      double top = (py < groove_half_width && py > -groove_half_width) ? -depth : 0.0;
      if (i == 0 && (j == 0 || j == -1)) top -= pit;  // the pit is mirrored in the full model
      x.push_back(px);
      y.push_back(py);
      z.push_back(top - 0.5 * kS);
    }
  s.p.resize(x.size());
  s.p.n_real = x.size();
  s.p.x = x;
  s.p.y = y;
  s.p.z = z;
  s.attached.assign(x.size(), 1);
  return s;
}

double depth_of(const Surface& s, bool mirrored) {
  TargetView v;
  v.particles = &s.p;
  v.attached = &s.attached;
  v.spacing = kS;
  v.x_lo = -14 * kS;
  v.x_hi = 14 * kS;
  v.y_hi = 14 * kS;
  v.mirrored = mirrored;
  return crater_depth(v);
}

}  // namespace

TEST_CASE("Crater depth of a half model read with its mirror equals the full model's", "[unit][outputs]") {
  SECTION("a groove one column wide on each side of the plane is flattened by the neighbour filter") {
    // The filter takes the highest point of each bin and its 8 neighbours, so a groove one column wide
    // reads as no crater in the full model. Without the mirror the half model's empty bins next to the
    // plane see one side only and read the groove at its full 30 um.
    const Surface full = surface(false, kS, 3e-5), half = surface(true, kS, 3e-5);
    CHECK(depth_of(full, false) == Approx(0.0).margin(1e-12));
    CHECK(depth_of(half, true) == Approx(depth_of(full, false)).margin(1e-12));
    CHECK(depth_of(half, false) == Approx(3e-5).epsilon(1e-12));  // what the one-sided reading gave
  }
  SECTION("a groove four columns wide reads its depth in both") {
    const Surface full = surface(false, 2 * kS, 3e-5), half = surface(true, 2 * kS, 3e-5);
    CHECK(depth_of(full, false) == Approx(3e-5).epsilon(1e-12));
    CHECK(depth_of(half, true) == Approx(3e-5).epsilon(1e-12));
  }
  SECTION("a pit under a wide groove") {
    const Surface full = surface(false, 3 * kS, 1e-5, 2e-5), half = surface(true, 3 * kS, 1e-5, 2e-5);
    CHECK(depth_of(half, true) == Approx(depth_of(full, false)).epsilon(1e-12));
    CHECK(depth_of(full, false) == Approx(1e-5).epsilon(1e-12));  // the pit is one column: filtered out
  }
}
