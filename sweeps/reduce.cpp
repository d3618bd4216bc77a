#include "sweeps/reduce.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "sweeps/stats.hpp"

namespace erosion {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

void count_left_out(Usable u, LeftOut& l) {
  if (u == Usable::zero_rate) ++l.zero_rate;
  if (u == Usable::not_computed) ++l.not_computed;
  if (u == Usable::unresolved) ++l.unresolved;
  if (u == Usable::not_steady) ++l.not_steady;
}

// Two-sided 95 % interval of a slope with standard error `se` on `dof` degrees of freedom.
void set_interval(ExponentFit& f, double se, int dof) {
  f.dof = dof;
  if (dof >= 1) {
    const double t = student_t_quantile(0.975, dof);
    f.ci95_low = f.N - t * se;
    f.ci95_high = f.N + t * se;
  } else {
    f.ci95_low = f.ci95_high = kNaN;
  }
}
}  // namespace

Usable usable_rate(double e) {
  if (!std::isfinite(e)) return Usable::not_computed;
  return e > 0 ? Usable::yes : Usable::zero_rate;  // a least-squares slope of a cumulative loss is >= 0
}

std::vector<double> removed_mass_mg(const CaseResult& r, RemovedMass measure) {
  std::vector<double> out(r.cumulative_mass_loss_kg.size());
  const bool fragments = measure == RemovedMass::failed_and_detached;
  for (std::size_t i = 0; i < out.size(); ++i) {
    const double detached =
        fragments && i < r.cumulative_detached_mass_kg.size() ? r.cumulative_detached_mass_kg[i] : 0.0;
    out[i] = (r.cumulative_mass_loss_kg[i] + detached) * 1e6;
  }
  return out;
}

double erosion_rate_mg_per_g(const CaseResult& r, RemovedMass measure) {
  const std::size_t n = r.cumulative_mass_loss_kg.size();
  if (r.status != CaseStatus::ok || n < 2) return kNaN;
  std::vector<double> x(n);
  for (std::size_t i = 0; i < n; ++i) x[i] = (i + 1) * r.impacting_mass_per_impact_kg * 1e3;  // g
  return fit_line(x, removed_mass_mg(r, measure)).slope;
}

std::optional<SteadyState> case_steady_state(const CaseResult& r, RemovedMass measure) {
  if (r.status != CaseStatus::ok || r.cumulative_mass_loss_kg.size() < static_cast<std::size_t>(kMinSteadyImpacts))
    return std::nullopt;
  const double quantum_mg = std::isfinite(r.loss_quantum_kg) ? r.loss_quantum_kg * 1e6 : 0.0;
  return steady_state(removed_mass_mg(r, measure), r.impacting_mass_per_impact_kg * 1e3, quantum_mg);
}

std::vector<std::string> case_warnings(const CaseResult& r) {
  std::vector<std::string> w;
  if (std::isfinite(r.hourglass_energy_ratio) && r.hourglass_energy_ratio > kHourglassWarnRatio) {
    char buf[200];
    std::snprintf(buf, sizeof buf,
                  "hourglass: FE hourglass dissipation is %.1f %% of the FE internal energy's peak (above %.0f %%); "
                  "the FE block's answer is suspect",
                  100 * r.hourglass_energy_ratio, 100 * kHourglassWarnRatio);
    w.emplace_back(buf);
  }
  return w;
}

std::optional<ExponentFit> fit_exponent(const std::vector<double>& v, const std::vector<double>& e) {
  std::vector<double> lx, ly;
  LeftOut left_out;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Usable u = usable_rate(e[i]);
    if (u == Usable::yes) {
      lx.push_back(std::log(v[i]));
      ly.push_back(std::log(e[i]));
    }
    count_left_out(u, left_out);
  }
  if (lx.size() < 2 || std::all_of(lx.begin(), lx.end(), [&](double x) { return x == lx[0]; })) return std::nullopt;
  const LineFit f = fit_line(lx, ly);
  ExponentFit out;
  out.points = f.n;
  out.left_out = left_out;
  out.N = f.slope;
  out.r2 = f.r2;
  out.prefactors = {{0.0, std::exp(f.intercept)}};  // the angle is set by the caller (fit_table)
  set_interval(out, f.slope_std_error, f.n - 2);
  return out;
}

namespace {
// Pooled fit over samples: demean ln V and ln E within each angle, then one
// slope through all: ln E = ln k_a + N ln V, with n points in `groups`
// angles, leaves n - groups - 1 degrees of freedom (one mean per angle, one slope).
std::optional<ExponentFit> pooled_over(const std::vector<double>& angles, const std::vector<RateSample>& samples) {
  double sxx = 0, sxy = 0, syy = 0;
  int n = 0, groups = 0;
  LeftOut left_out;
  struct Means { double angle, mx, my; };
  std::vector<Means> means;
  for (std::size_t ia = 0; ia < angles.size(); ++ia) {
    std::vector<double> lx, ly;
    for (const RateSample& x : samples) {
      if (x.angle_index != ia) continue;
      if (x.use == Usable::yes) {
        lx.push_back(std::log(x.velocity_m_s));
        ly.push_back(std::log(x.rate_mg_per_g));
      }
      count_left_out(x.use, left_out);
    }
    double mx = 0, my = 0;
    for (std::size_t i = 0; i < lx.size(); ++i) { mx += lx[i]; my += ly[i]; }
    if (!lx.empty()) { mx /= lx.size(); my /= ly.size(); }
    double gxx = 0;
    for (double v : lx) gxx += (v - mx) * (v - mx);
    if (lx.size() < 2 || !(gxx > 0)) {  // no within-angle slope
      left_out.alone_at_angle += static_cast<int>(lx.size());
      continue;
    }
    for (std::size_t i = 0; i < lx.size(); ++i) {
      sxx += (lx[i] - mx) * (lx[i] - mx);
      sxy += (lx[i] - mx) * (ly[i] - my);
      syy += (ly[i] - my) * (ly[i] - my);
    }
    means.push_back({angles[ia], mx, my});
    n += static_cast<int>(lx.size());
    ++groups;
  }
  if (groups == 0 || !(sxx > 0)) return std::nullopt;
  ExponentFit out;
  out.points = n;
  out.left_out = left_out;
  out.N = sxy / sxx;
  const double sse = std::max(syy - out.N * sxy, 0.0);
  out.r2 = syy > 0 ? 1.0 - sse / syy : 1.0;
  const int dof = n - groups - 1;
  set_interval(out, dof >= 1 ? std::sqrt(sse / dof / sxx) : kNaN, dof);
  for (const Means& m : means) out.prefactors.push_back({m.angle, std::exp(m.my - out.N * m.mx)});
  return out;
}

std::vector<RateSample> table_samples(const RateTable& t) {
  std::vector<RateSample> out;
  for (std::size_t ia = 0; ia < t.angles_deg.size(); ++ia)
    for (std::size_t iv = 0; iv < t.velocities_m_s.size(); ++iv)
      out.push_back({ia, t.velocities_m_s[iv], t.at(ia, iv), usable_rate(t.at(ia, iv))});
  return out;
}
}  // namespace

std::optional<ExponentFit> fit_pooled(const RateTable& t) { return pooled_over(t.angles_deg, table_samples(t)); }

std::vector<ExponentFit> fit_samples(const std::vector<double>& angles, const std::vector<RateSample>& samples) {
  std::vector<ExponentFit> out;
  for (std::size_t ia = 0; ia < angles.size(); ++ia) {
    std::vector<double> v, e;
    LeftOut extra;  // the reasons fit_exponent cannot see (it reads only the rates)
    for (const RateSample& x : samples) {
      if (x.angle_index != ia) continue;
      if (x.use == Usable::unresolved || x.use == Usable::not_steady) {
        count_left_out(x.use, extra);
        continue;
      }
      v.push_back(x.velocity_m_s);
      e.push_back(x.rate_mg_per_g);
    }
    if (auto f = fit_exponent(v, e)) {
      f->angle_deg = angles[ia];
      f->prefactors[0].angle_deg = angles[ia];
      f->left_out.unresolved = extra.unresolved;
      f->left_out.not_steady = extra.not_steady;
      out.push_back(*f);
    }
  }
  if (auto p = pooled_over(angles, samples)) out.push_back(*p);
  return out;
}

std::vector<ExponentFit> fit_table(const RateTable& t) { return fit_samples(t.angles_deg, table_samples(t)); }

std::string fit_caveat(double N, int points, bool has_interval) {
  char buf[160];
  if (points <= 2)
    std::snprintf(buf, sizeof buf, "N = %.3g from %d points — no interval, not a measurement", N, points);
  else if (!has_interval)
    std::snprintf(buf, sizeof buf, "N = %.3g from %d points — no degrees of freedom left, no interval", N, points);
  else
    return "";
  return buf;
}

}  // namespace erosion
