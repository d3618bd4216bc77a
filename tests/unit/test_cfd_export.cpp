// The CFD export fits (sweeps/cfd_export.hpp) recover known coefficients
// from data made with each model's own form, and refuse what the points
// cannot determine, saying why.
#include <catch2/catch.hpp>
#include <cmath>

#include "core/input_error.hpp"
#include "core/splitmix.hpp"
#include "sweeps/cfd_export.hpp"

using namespace erosion;

namespace {
const std::vector<double> kAngles = {15, 30, 45, 60, 75, 90}, kSpeeds = {60, 75, 90, 105};
const Coefficient& find(const ExportFit& f, const std::string& name) {
  for (const auto& c : f.coefficients)
    if (c.name == name) return c;
  FAIL("no coefficient " << name);
  return f.coefficients.front();
}
}  // namespace

TEST_CASE("Export fluent: C, b and f(alpha) of R = C f V^b are recovered", "[unit][export]") {
  const std::vector<double> f = {0.4, 0.9, 1.0, 0.7, 0.5, 0.3};  // max at 45 deg
  const double C_kg = 2e-9, b = 2.3;                                // kg/kg/(m/s)^b
  std::uint64_t seed = 5;
  std::vector<RatePoint> exact, noisy;
  for (std::size_t a = 0; a < kAngles.size(); ++a)
    for (double v : kSpeeds) {
      const double e = 1e3 * C_kg * f[a] * std::pow(v, b);  // mg/g
      exact.push_back({"", kAngles[a], v, e});
      noisy.push_back({"", kAngles[a], v, e * std::exp(0.05 * (unit_uniform(seed) - 0.5))});
    }
  const ExportFit fit = fit_export(ExportModel::fluent, exact);
  CHECK(find(fit, "C").value == Approx(C_kg).epsilon(1e-9));
  CHECK(find(fit, "b").value == Approx(b).epsilon(1e-9));
  CHECK(find(fit, "f(30 deg)").value == Approx(0.9).epsilon(1e-9));
  CHECK(find(fit, "f(45 deg)").value == Approx(1.0).epsilon(1e-12));
  CHECK(fit.dof == 24 - 7);
  CHECK(fit.rms_ln_residual < 1e-9);
  const ExportFit n = fit_export(ExportModel::fluent, noisy);
  CHECK(find(n, "b").ci95_low < b);
  CHECK(find(n, "b").ci95_high > b);
  CHECK(find(n, "b").value == Approx(b).margin(0.1));
  // A 5 % error in one rate moves the fit: the residuals show it.
  exact[0].rate_mg_per_g *= 1.05;
  CHECK(fit_export(ExportModel::fluent, exact).rms_ln_residual > 1e-3);
}

TEST_CASE("Export oka: K, k2, n1 and n2 are recovered with Hv from the material", "[unit][export]") {
  const double K = 3e-6, k2 = 2.4, n1 = 0.8, n2 = 1.6, hv = 3.42;
  std::vector<RatePoint> p;
  for (double a : kAngles)
    for (double v : kSpeeds) {
      const double s = std::sin(a * M_PI / 180);
      p.push_back({"", a, v, K * std::pow(v, k2) * std::pow(s, n1) * std::pow(1 + hv * (1 - s), n2)});
    }
  const ExportFit fit = fit_export(ExportModel::oka, p, hv);
  CHECK(find(fit, "K").value == Approx(K).epsilon(1e-8));
  CHECK(find(fit, "k2").value == Approx(k2).epsilon(1e-9));
  CHECK(find(fit, "n1").value == Approx(n1).epsilon(1e-8));
  CHECK(find(fit, "n2").value == Approx(n2).epsilon(1e-8));
  CHECK(find(fit, "E90 at V_ref = 105 m/s").value == Approx(1e-3 * K * std::pow(105.0, k2)).epsilon(1e-8));
  // Hv 5 % off: the form no longer fits exactly.
  CHECK(fit_export(ExportModel::oka, p, 1.05 * hv).rms_ln_residual > 1e-3);
  CHECK_THROWS_AS(fit_export(ExportModel::oka, p, 0.0), InputError);
}

TEST_CASE("Export finnie: K of E = K V^2 f(alpha) is recovered; 90 deg cannot enter", "[unit][export]") {
  const double K = 4e-4;
  std::vector<RatePoint> p;
  for (double a : kAngles)
    for (double v : kSpeeds) {
      const double r = a * M_PI / 180;
      const double f = std::tan(r) <= 1.0 / 3 ? std::sin(2 * r) - 3 * std::sin(r) * std::sin(r) : std::cos(r) * std::cos(r) / 3;
      p.push_back({"x", a, v, a == 90 ? 1.0 : K * v * v * f});
    }
  const ExportFit fit = fit_export(ExportModel::finnie, p);
  CHECK(find(fit, "K").value == Approx(K).epsilon(1e-9));
  CHECK(fit.left_out.size() == 4);  // the four 90 deg points
  CHECK(fit.residuals.size() == 20);
}

TEST_CASE("Export: fits the points cannot determine are refused with the reason", "[unit][export]") {
  std::vector<RatePoint> one_speed, two_angles;
  for (double a : kAngles) one_speed.push_back({"", a, 75, 1.0 + a / 90});
  for (double a : {30.0, 90.0})
    for (double v : kSpeeds) two_angles.push_back({"", a, v, 1e-4 * v * v});
  try {
    fit_export(ExportModel::fluent, one_speed);
    FAIL("accepted");
  } catch (const InputError& e) {
    CHECK(e.pointer() == "--model fluent");
    CHECK_THAT(e.rule(), Catch::Matchers::Contains("two speeds"));
  }
  try {
    fit_export(ExportModel::oka, two_angles, 3.42);
    FAIL("accepted");
  } catch (const InputError& e) {
    CHECK_THAT(e.rule(), Catch::Matchers::Contains("three angles"));
  }
  CHECK_THROWS_AS(fit_export(ExportModel::finnie, {{"", 90, 60, 1.0}, {"", 45, 60, 1.0}}), InputError);
  ExportModel m;
  CHECK(!export_model_from_name("dnv", m));
  CHECK(export_model_from_name("oka", m));
}
