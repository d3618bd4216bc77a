// Aim points (scene/impact_pattern.hpp) and fragments (sph/fragments.hpp).
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <vector>

#include "scene/impact_pattern.hpp"
#include "sph/fragments.hpp"

using namespace erosion;

TEST_CASE("Patch: aim points are reproducible from the seed, stay in the square and fill it uniformly",
          "[unit][pattern]") {
  ImpactSpec im;
  im.pattern = ImpactPattern::patch;
  im.count = 400;
  im.patch_side_m = 300e-6;
  im.seed = 42;
  const auto a = impact_offsets(im), b = impact_offsets(im);
  REQUIRE(a.size() == 400);
  CHECK(a == b);
  im.seed = 43;
  CHECK(impact_offsets(im) != a);
  // Uniform on [-L/2, L/2]: mean 0 (sd L / sqrt(12 n) = 4.3 um), variance L^2 / 12
  // (sd of the sample variance about 4.5 % at n = 400); each quadrant holds 100 +- 8.7.
  double mx = 0, my = 0, vx = 0;
  int quadrant[4] = {0, 0, 0, 0};
  for (const auto& [x, y] : a) {
    CHECK(std::fabs(x) <= 150e-6);
    CHECK(std::fabs(y) <= 150e-6);
    mx += x / 400;
    my += y / 400;
    vx += x * x / 400;
    ++quadrant[(x > 0) + 2 * (y > 0)];
  }
  CHECK(std::fabs(mx) < 3 * 4.3e-6);
  CHECK(std::fabs(my) < 3 * 4.3e-6);
  CHECK(vx == Approx(300e-6 * 300e-6 / 12).epsilon(0.15));
  for (int q : quadrant) CHECK(std::abs(q - 100) < 30);
  // A planned side (0 in the spec) is taken from the plan.
  im.patch_side_m = 0;
  CHECK_THROWS(impact_offsets(im));
  for (const auto& [x, y] : impact_offsets(im, 100e-6)) CHECK(std::fmax(std::fabs(x), std::fabs(y)) <= 50e-6);
}

TEST_CASE("Replicate seeds: replicate 1 keeps the spec's seed, the others are distinct", "[unit][pattern]") {
  CHECK(replicate_seed(7, 1) == 7);
  std::vector<std::uint64_t> seen;
  for (std::uint64_t s : {1ULL, 2ULL, 3ULL})
    for (int r = 1; r <= 20; ++r) seen.push_back(replicate_seed(s, r));
  std::sort(seen.begin(), seen.end());
  CHECK(std::adjacent_find(seen.begin(), seen.end()) == seen.end());
}

TEST_CASE("Fragments: hand-built clusters, bonds of 1.5 spacings, failed particles bond to nothing",
          "[unit][fragments]") {
  // A 4 x 4 x 2 block (the target), a 2-particle piece 3 spacings above it, a
  // single particle 1.4 spacings off the block's edge (bonded: a corner
  // neighbour is 1.41), and a particle joined only through a failed one.
  const double s = 1e-5;
  std::vector<double> x, y, z;
  auto add = [&](double i, double j, double k) {
    x.push_back(i * s);
    y.push_back(j * s);
    z.push_back(k * s);
  };
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      for (int k = 0; k < 2; ++k) add(i, j, k);
  add(0, 0, 4), add(1, 0, 4);  // piece of two: 32, 33
  add(4.4, 0, 0);              // 34: 1.4 s from (3, 0, 0): bonded
  add(-1, 0, 0);               // 35: failed, touches the block
  add(-2, 0, 0);               // 36: bonded only to the failed one: a fragment
  add(1.5, 0, 6);              // 37: failed, far off (debris)
  const std::size_t n = x.size();
  std::vector<double> m(n, 2.0);
  std::vector<std::uint8_t> failed(n, 0);
  failed[35] = failed[37] = 1;
  sph::NeighbourList list;
  list.build(x.data(), y.data(), z.data(), n, n, 2.4 * s);
  const sph::Clusters c = sph::find_clusters(x.data(), y.data(), z.data(), m.data(), failed.data(), n, list, 1.5 * s);
  CHECK(c.target_mass == Approx(2.0 * 33));  // the block and particle 34
  CHECK(c.fragments == 2);                    // the piece of two, particle 36
  CHECK(c.fragment_mass == Approx(2.0 * 3));
  CHECK(c.largest_fragment_mass == Approx(4.0));
  CHECK(c.on_target[34] == 1);
  CHECK(c.on_target[32] == 0);
  CHECK(c.on_target[35] == 0);  // failed: not target, not fragment
  CHECK(c.on_target[36] == 0);
  // At a bond of 1.3 spacings particle 34 (1.4 off) is a fragment of its own.
  const sph::Clusters tight = sph::find_clusters(x.data(), y.data(), z.data(), m.data(), failed.data(), n, list, 1.3 * s);
  CHECK(tight.fragments == 3);
}
