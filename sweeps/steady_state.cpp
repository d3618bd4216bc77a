#include "sweeps/steady_state.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>
#include <stdexcept>

#include "sweeps/stats.hpp"

namespace erosion {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Residual sum of squares of y = c + s1 x + s2 max(0, x - k) over x = 0..n
// (y_0 = 0: nothing is lost before the first impact). k = 0: one line.
// `rises`: the slope after the join is above the one before (s2 > 0).
double hinge_sse(const std::vector<double>& y, int k, bool& rises) {
  const int cols = k > 0 ? 3 : 2;
  Eigen::MatrixXd a(y.size(), cols);
  Eigen::VectorXd b(y.size());
  for (std::size_t i = 0; i < y.size(); ++i) {
    const double x = static_cast<double>(i);
    a(i, 0) = 1.0;
    a(i, 1) = x;
    if (k > 0) a(i, 2) = std::max(0.0, x - k);
    b(i) = y[i];
  }
  const Eigen::VectorXd coef = a.colPivHouseholderQr().solve(b);
  rises = k == 0 || coef(2) > 0;
  return (a * coef - b).squaredNorm();
}

struct MeanSe {
  double mean = 0, se = kNaN;
  int n = 0;
};
MeanSe mean_se(const std::vector<double>& v, std::size_t from, std::size_t to) {
  MeanSe m;
  m.n = static_cast<int>(to - from);
  if (m.n <= 0) return m;
  for (std::size_t i = from; i < to; ++i) m.mean += v[i];
  m.mean /= m.n;
  if (m.n < 2) return m;
  double ss = 0;
  for (std::size_t i = from; i < to; ++i) ss += (v[i] - m.mean) * (v[i] - m.mean);
  m.se = std::sqrt(ss / (m.n - 1) / m.n);
  return m;
}
}  // namespace

const char* steady_status_name(SteadyStatus s) {
  switch (s) {
    case SteadyStatus::steady: return "steady";
    case SteadyStatus::not_steady: return "not steady";
    case SteadyStatus::unresolved: return "unresolved";
  }
  return "?";
}

SteadyState steady_state(const std::vector<double>& cumulative_mg, double erodent_g, double particle_mg) {
  const int n = static_cast<int>(cumulative_mg.size());
  if (n < kMinSteadyImpacts) throw std::invalid_argument("steady_state: needs at least 6 impacts");
  if (!(erodent_g > 0)) throw std::invalid_argument("steady_state: the erodent mass must be positive");
  SteadyState s;
  s.impacts = n;
  std::vector<double> y(n + 1, 0.0), d(n);
  for (int i = 0; i < n; ++i) {
    y[i + 1] = cumulative_mg[i];
    d[i] = cumulative_mg[i] - (i > 0 ? cumulative_mg[i - 1] : 0.0);
  }
  // The join: the least residual over every k that leaves kMinSteadyImpacts
  // after it and after which the loss per impact is higher than before (an
  // incubation); a join where it falls is no incubation, and the thirds
  // below then say that the rate is not steady.
  double best = std::numeric_limits<double>::infinity();
  for (int k = 0; k <= n - kMinSteadyImpacts; ++k) {
    bool rises = true;
    const double sse = hinge_sse(y, k, rises);
    if (rises && sse < best * (1 - 1e-12)) {
      best = sse;
      s.incubation_impacts = k;
    }
  }
  const int k = s.incubation_impacts;
  s.incubation_erodent_g = k * erodent_g;
  // Batch means over the steady increments, the last b x m of them.
  const int steady = n - k;
  s.batches = std::min(kMaxBatches, steady);
  s.batch_size = steady / s.batches;
  const int first = n - s.batches * s.batch_size;
  std::vector<double> means(s.batches, 0.0);
  for (int b = 0; b < s.batches; ++b) {
    for (int j = 0; j < s.batch_size; ++j) means[b] += d[first + b * s.batch_size + j];
    means[b] /= s.batch_size;
  }
  const MeanSe bm = mean_se(means, 0, means.size());
  s.rate_mg_per_g = bm.mean / erodent_g;
  const double t = s.batches >= 2 ? student_t_quantile(0.975, s.batches - 1) : kNaN;
  s.ci95_low = (bm.mean - t * bm.se) / erodent_g;
  s.ci95_high = (bm.mean + t * bm.se) / erodent_g;
  // The thirds of the whole run: a steady rate has stopped moving.
  const std::size_t t1 = n / 3, t2 = 2 * n / 3;
  const MeanSe mid = mean_se(d, t1, t2), last = mean_se(d, t2, n);
  s.middle_third_mg_per_g = mid.mean / erodent_g;
  s.last_third_mg_per_g = last.mean / erodent_g;
  const double se2 = mid.se * mid.se + last.se * last.se;
  // Welch-Satterthwaite degrees of freedom of the difference.
  double dof = 1;
  if (se2 > 0) {
    const double a = std::pow(mid.se, 4) / (mid.n - 1), b = std::pow(last.se, 4) / (last.n - 1);
    dof = std::max(1.0, se2 * se2 / (a + b));
  }
  s.thirds_difference_bound_mg_per_g = student_t_quantile(0.975, dof) * std::sqrt(se2) / erodent_g;
  char buf[240];
  if (!(bm.mean > 0) || particle_mg > kUnresolvedParticleShare * bm.mean) {
    s.status = SteadyStatus::unresolved;
    if (bm.mean > 0)
      std::snprintf(buf, sizeof buf, "one particle (%.3g ug) is %.0f %% of the steady loss per impact (%.3g ug; above %.0f %%)",
                    1e3 * particle_mg, 100 * particle_mg / bm.mean, 1e3 * bm.mean, 100 * kUnresolvedParticleShare);
    else
      std::snprintf(buf, sizeof buf, "no mass removed after the incubation (%d of %d impacts)", k, n);
    s.reason = buf;
  } else if (std::fabs(last.mean - mid.mean) > s.thirds_difference_bound_mg_per_g * erodent_g) {
    s.status = SteadyStatus::not_steady;
    std::snprintf(buf, sizeof buf,
                  "the last third loses %.3g mg/g, the middle third %.3g mg/g: they differ by more than %.3g (95 %%)",
                  s.last_third_mg_per_g, s.middle_third_mg_per_g, s.thirds_difference_bound_mg_per_g);
    s.reason = buf;
  } else {
    s.status = SteadyStatus::steady;
  }
  return s;
}

SteadyByCount steady_by_count(const std::vector<double>& cumulative_mg, double erodent_g, double particle_mg,
                              int step) {
  SteadyByCount out;
  const int n = static_cast<int>(cumulative_mg.size());
  for (int k = 2 * step; k < n; k += step) out.impacts.push_back(k);
  out.impacts.push_back(n);
  for (int k : out.impacts)
    out.states.push_back(steady_state(std::vector<double>(cumulative_mg.begin(), cumulative_mg.begin() + k), erodent_g,
                                      particle_mg));
  const SteadyState& last = out.states.back();
  if (!std::isfinite(last.ci95_low)) return out;
  // The first count from which every later rate lies inside the final interval.
  for (std::size_t i = out.states.size(); i-- > 0;) {
    const double r = out.states[i].rate_mg_per_g;
    if (r < last.ci95_low || r > last.ci95_high) break;
    out.settled_at = out.impacts[i];
  }
  if (out.settled_at == n) out.settled_at = 0;  // only the last: not settled before it
  return out;
}

ReplicateMean replicate_mean(const std::vector<double>& values) {
  ReplicateMean r;
  r.replicates = static_cast<int>(values.size());
  if (values.empty()) {
    r.mean = r.ci95_low = r.ci95_high = r.std_dev = kNaN;
    return r;
  }
  const MeanSe m = mean_se(values, 0, values.size());
  r.mean = m.mean;
  r.std_dev = r.replicates >= 2 ? m.se * std::sqrt(static_cast<double>(r.replicates)) : kNaN;
  const double t = r.replicates >= 2 ? student_t_quantile(0.975, r.replicates - 1) : kNaN;
  r.ci95_low = m.mean - t * m.se;
  r.ci95_high = m.mean + t * m.se;
  return r;
}

}  // namespace erosion
