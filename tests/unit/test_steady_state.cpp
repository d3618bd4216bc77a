// The steady-state measure (sweeps/steady_state.hpp) on synthetic cumulative
// mass-loss curves: an incubation without loss, then independent losses per
// impact with a known mean.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/splitmix.hpp"
#include "sweeps/reduce.hpp"
#include "sweeps/steady_state.hpp"

using namespace erosion;

namespace {
// Losses per impact: gamma(2) x mean / 2 (skewed, never negative, CV 0.71),
// after `incubation` impacts that lose nothing.
std::vector<double> synthetic_curve(std::uint64_t& seed, int n, int incubation, double mean_mg) {
  std::vector<double> m(n);
  double total = 0;
  for (int i = 0; i < n; ++i) {
    if (i >= incubation) {
      const double g = -std::log(1 - unit_uniform(seed)) - std::log(1 - unit_uniform(seed));
      total += 0.5 * g * mean_mg;
    }
    m[i] = total;
  }
  return m;
}
}  // namespace

TEST_CASE("Steady state: an exact incubation-then-linear curve gives its join and slope", "[unit][steady]") {
  std::vector<double> m(60);
  for (int i = 0; i < 60; ++i) m[i] = i + 1 > 20 ? 0.3 * (i + 1 - 20) : 0.0;  // 0.3 mg per impact after 20
  const SteadyState s = steady_state(m, 0.5, 1e-4);
  CHECK(s.incubation_impacts == 20);
  CHECK(s.incubation_erodent_g == Approx(10.0));
  CHECK(s.rate_mg_per_g == Approx(0.6).epsilon(1e-12));
  CHECK(s.ci95_low == Approx(0.6).epsilon(1e-9));
  CHECK(s.status == SteadyStatus::steady);
}

TEST_CASE("Steady state: the slope of noisy curves is recovered and its 95 % interval covers it 93-97 % of the time",
          "[unit][steady]") {
  // 400 draws of 120 impacts, incubation 30, 0.2 mg per impact, erodent 0.5 g:
  // true rate 0.4 mg/g. Measured over 4000 draws: coverage 95.4 %, mean rate
  // +0.9 % (the join's selection leans late), join within 5 impacts of 30 in
  // 92.7 %; these 400: coverage 93.75 %. The interval from 1.96 in place of
  // t(9) covers 92.2 % over 4000 draws (caught); t on b in place of b - 1
  // degrees of freedom moves it by 0.3 % (not: the replicate test below checks
  // the degrees of freedom).
  std::uint64_t seed = 12345;
  int covered = 0, near_join = 0;
  double sum = 0;
  const int draws = 400;
  for (int k = 0; k < draws; ++k) {
    const SteadyState s = steady_state(synthetic_curve(seed, 120, 30, 0.2), 0.5, 1e-4);
    if (s.ci95_low <= 0.4 && 0.4 <= s.ci95_high) ++covered;
    if (std::abs(s.incubation_impacts - 30) <= 5) ++near_join;
    sum += s.rate_mg_per_g;
  }
  const double coverage = static_cast<double>(covered) / draws;
  INFO("coverage " << coverage << ", mean rate " << sum / draws << ", joins near 30: " << near_join);
  CHECK(coverage >= 0.93);
  CHECK(coverage <= 0.97);
  CHECK(sum / draws == Approx(0.4).epsilon(0.025));  // +0.9 % bias, standard error ~0.4 %
  CHECK(near_join >= 0.88 * draws);
}

TEST_CASE("Steady state: a rate still rising is not steady, a coarse particle is unresolved", "[unit][steady]") {
  // Loss per impact growing linearly: the last third loses ~1.7x the middle's.
  std::vector<double> m(60);
  double total = 0;
  for (int i = 0; i < 60; ++i) m[i] = (total += 0.01 * (i + 1));
  const SteadyState rising = steady_state(m, 0.5, 1e-6);
  CHECK(rising.status == SteadyStatus::not_steady);
  CHECK(rising.last_third_mg_per_g > rising.middle_third_mg_per_g);
  // 0.2 mg per impact, particle 0.02 mg: 10 % of it.
  std::uint64_t seed = 7;
  const std::vector<double> c = synthetic_curve(seed, 60, 10, 0.2);
  CHECK(steady_state(c, 0.5, 0.02).status == SteadyStatus::unresolved);
  CHECK(steady_state(c, 0.5, 0.002).status == SteadyStatus::steady);
  CHECK(steady_state(std::vector<double>(30, 0.0), 0.5, 1e-6).status == SteadyStatus::unresolved);
  CHECK_THROWS(steady_state(std::vector<double>(5, 0.0), 0.5, 1e-6));
}

TEST_CASE("Replicates: mean with the t interval on k - 1 degrees of freedom", "[unit][steady]") {
  const ReplicateMean r = replicate_mean({1.0, 2.0, 3.0});
  CHECK(r.mean == Approx(2.0));
  CHECK(r.std_dev == Approx(1.0));
  // t(0.975, 2) = 4.303; se = 1 / sqrt(3).
  CHECK(r.ci95_high - r.mean == Approx(4.303 / std::sqrt(3.0)).epsilon(1e-3));
  CHECK(std::isnan(replicate_mean({1.0}).ci95_low));
}

TEST_CASE("Velocity exponent over replicates: a known N is recovered, left-out rates are counted by reason",
          "[unit][steady]") {
  // E = k(a) V^2.4 x exp(0.1 z), z standard normal (Box-Muller), 3 angles x
  // 4 speeds x 3 replicates, 400 draws. The pooled N's standard error is
  // about 0.1 / sqrt(9 x 0.175) = 0.08. Measured: pooled interval covers 2.4
  // in 94.75 % of these draws (94.5 % of 4000), the 30 deg one in 93.5 %
  // (94.6 %); mean pooled N 2.3989.
  std::uint64_t seed = 2024;
  auto normal = [&] {
    const double u1 = 1 - unit_uniform(seed), u2 = unit_uniform(seed);
    return std::sqrt(-2 * std::log(u1)) * std::cos(2 * M_PI * u2);
  };
  const std::vector<double> angles = {30, 60, 90}, speeds = {60, 75, 90, 105}, k = {3e-5, 2e-5, 1e-5};
  auto draw = [&] {
    std::vector<RateSample> samples;
    for (std::size_t a = 0; a < angles.size(); ++a)
      for (double v : speeds)
        for (int r = 0; r < 3; ++r)
          samples.push_back({a, v, k[a] * std::pow(v, 2.4) * std::exp(0.1 * normal()), Usable::yes});
    return samples;
  };
  int pooled_covers = 0, angle_covers = 0;
  double sum = 0;
  for (int d = 0; d < 400; ++d) {
    const std::vector<ExponentFit> f = fit_samples(angles, draw());
    REQUIRE(f.size() == 4);
    pooled_covers += f.back().ci95_low <= 2.4 && 2.4 <= f.back().ci95_high;
    angle_covers += f[0].ci95_low <= 2.4 && 2.4 <= f[0].ci95_high;
    sum += f.back().N;
  }
  CHECK(pooled_covers >= 0.93 * 400);
  CHECK(pooled_covers <= 0.97 * 400);
  CHECK(angle_covers >= 0.92 * 400);
  CHECK(angle_covers <= 0.98 * 400);
  CHECK(sum / 400 == Approx(2.4).margin(0.015));  // standard error of the mean 0.004

  std::vector<RateSample> samples = draw();
  const std::vector<ExponentFit> fits = fit_samples(angles, samples);
  const ExponentFit& pooled = fits.back();
  CHECK(!pooled.angle_deg);
  CHECK(pooled.points == 36);
  CHECK(pooled.dof == 36 - 3 - 1);  // one mean per angle, one slope
  for (std::size_t a = 0; a < 3; ++a) CHECK(fits[a].points == 12);
  // Reasons: one unresolved, one not steady, one zero at 30 deg.
  samples[0].use = Usable::unresolved;
  samples[1].use = Usable::not_steady;
  samples[2].rate_mg_per_g = 0;
  samples[2].use = Usable::zero_rate;
  const std::vector<ExponentFit> again = fit_samples(angles, samples);
  CHECK(again[0].points == 9);
  CHECK(again[0].left_out.unresolved == 1);
  CHECK(again[0].left_out.not_steady == 1);
  CHECK(again[0].left_out.zero_rate == 1);
  CHECK(again.back().left_out.total() == 3);
  CHECK(again.back().points == 33);
}

TEST_CASE("Steady state by impact count: the rate on the first n impacts and where it settles", "[unit][steady]") {
  std::vector<double> m(60);
  for (int i = 0; i < 60; ++i) m[i] = i + 1 > 20 ? 0.3 * (i + 1 - 20) : 0.0;
  const SteadyByCount b = steady_by_count(m, 0.5, 1e-4);
  REQUIRE(b.impacts.front() == 10);
  REQUIRE(b.impacts.back() == 60);
  CHECK(b.impacts.size() == 11);  // 10, 15, ..., 55, 60
  // Exact after the join: from 30 impacts on (24 steady ones at 25) the rate is 0.6 with a zero-width interval.
  CHECK(b.states.back().rate_mg_per_g == Approx(0.6));
  CHECK(b.settled_at == 30);
  CHECK(b.states[0].rate_mg_per_g < 0.6);  // 10 impacts: still incubating
}

TEST_CASE("Steady state: a loss per impact that falls is no incubation, and not steady", "[unit][steady]") {
  // 0.5 mg per impact for 25 impacts, then 0.1: the best two-segment fit
  // joins at 25 with a falling slope, which is not an incubation.
  std::vector<double> m(40);
  double total = 0;
  for (int i = 0; i < 40; ++i) m[i] = (total += i < 25 ? 0.5 : 0.1);
  const SteadyState s = steady_state(m, 0.5, 1e-6);
  CHECK(s.incubation_impacts < 25);
  CHECK(s.status == SteadyStatus::not_steady);
  CHECK(s.last_third_mg_per_g < s.middle_third_mg_per_g);
}
