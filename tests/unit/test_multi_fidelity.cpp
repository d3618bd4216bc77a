// The multi-fidelity correction (sweeps/multi_fidelity.hpp): exact when the
// expensive tier is the cheap one times a known log-linear factor; what it
// cannot use is left out and said.
#include <catch2/catch.hpp>
#include <cmath>

#include "core/splitmix.hpp"
#include "sweeps/multi_fidelity.hpp"

using namespace erosion;

namespace {
// A 6 x 4 grid with a cheap tier E_c = 1e-4 V^3 (1 + a/90); expensive at the
// corners and one inner point, E_c x exp(c0 + c1 a + c2 ln V) x noise.
std::vector<FidelityPoint> grid(double c0, double c1, double c2, double noise, std::uint64_t seed = 1) {
  std::vector<FidelityPoint> g;
  for (double a : {15.0, 30.0, 45.0, 60.0, 75.0, 90.0})
    for (double v : {60.0, 75.0, 90.0, 105.0}) {
      const double cheap = 1e-4 * v * v * v * (1 + a / 90);
      const bool expensive = ((a == 15 || a == 90) && (v == 60 || v == 105)) || (a == 45 && v == 75);
      const double e = cheap * std::exp(c0 + c1 * a + c2 * std::log(v) + noise * (unit_uniform(seed) - 0.5));
      g.push_back({a, v, cheap, expensive ? e : NAN});
    }
  return g;
}
}  // namespace

TEST_CASE("Multi-fidelity: an exact log-linear factor is recovered everywhere, leave-one-out errors vanish",
          "[unit][multi-fidelity]") {
  const auto g = grid(-3.0, 0.01, 0.7, 0.0);
  const Correction c = fit_correction(g);
  REQUIRE(c.fitted);
  CHECK(c.points == 5);
  CHECK(c.dof == 2);
  CHECK(c.c[0] == Approx(-3.0).epsilon(1e-9));
  CHECK(c.c[1] == Approx(0.01).epsilon(1e-9));
  CHECK(c.c[2] == Approx(0.7).epsilon(1e-9));
  for (std::size_t k = 0; k < g.size(); ++k) {
    const double truth = g[k].cheap_mg_per_g * std::exp(-3.0 + 0.01 * g[k].angle_deg + 0.7 * std::log(g[k].velocity_m_s));
    CHECK(c.corrected[k] == Approx(truth).epsilon(1e-9));
  }
  REQUIRE(c.loo.size() == 5);
  for (const auto& l : c.loo) CHECK(std::fabs(l.ln_error) < 1e-9);
  // The expensive tier = cheap x 3: c0 = ln 3, nothing else.
  const Correction three = fit_correction(grid(std::log(3.0), 0.0, 0.0, 0.0));
  CHECK(three.c[0] == Approx(std::log(3.0)).epsilon(1e-9));
  CHECK(std::fabs(three.c[1]) < 1e-12);
  const auto g3 = grid(std::log(3.0), 0.0, 0.0, 0.0);
  CHECK(three.corrected[7] == Approx(3 * g3[7].cheap_mg_per_g).epsilon(1e-9));
}

TEST_CASE("Multi-fidelity: with noise the prediction interval holds the truth; zeros are left out; too few refused",
          "[unit][multi-fidelity]") {
  const auto g = grid(-1.0, 0.02, 0.3, 0.1, 9);
  const Correction c = fit_correction(g);
  REQUIRE(c.fitted);
  int inside = 0;
  for (std::size_t k = 0; k < g.size(); ++k) {
    const double truth = g[k].cheap_mg_per_g * std::exp(-1.0 + 0.02 * g[k].angle_deg + 0.3 * std::log(g[k].velocity_m_s));
    inside += c.low[k] <= truth && truth <= c.high[k];
    CHECK(c.low[k] < c.corrected[k]);
    CHECK(c.corrected[k] < c.high[k]);
  }
  CHECK(inside == static_cast<int>(g.size()));
  // Two expensive zeros: three points left, no fit, and the reason.
  auto z = grid(-1.0, 0.02, 0.3, 0.0);
  z[0].expensive_mg_per_g = 0;   // 15 deg, 60 m/s
  z[23].expensive_mg_per_g = 0;  // 90 deg, 105 m/s
  const Correction none = fit_correction(z);
  CHECK(!none.fitted);
  CHECK(none.left_out.size() == 2);
  CHECK_THAT(none.why_not, Catch::Matchers::Contains("has 3"));
}
