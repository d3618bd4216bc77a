#include "sweeps/multi_fidelity.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <limits>

#include "sweeps/stats.hpp"

namespace erosion {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

Eigen::RowVector3d row(const FidelityPoint& p) { return {1.0, p.angle_deg, std::log(p.velocity_m_s)}; }

struct Ls {
  Eigen::Vector3d c;
  Eigen::Matrix3d xtx_inv;
  double s2 = kNaN;
  int dof = 0;
};

// Least squares of y on the rows of the points; false if they do not determine c.
bool solve(const std::vector<const FidelityPoint*>& pts, Ls& out) {
  Eigen::MatrixXd x(pts.size(), 3);
  Eigen::VectorXd y(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) {
    x.row(i) = row(*pts[i]);
    y(i) = std::log(pts[i]->expensive_mg_per_g / pts[i]->cheap_mg_per_g);
  }
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(x);
  if (qr.rank() < 3) return false;
  out.c = qr.solve(y);
  out.xtx_inv = (x.transpose() * x).inverse();
  out.dof = static_cast<int>(pts.size()) - 3;
  if (out.dof > 0) out.s2 = (x * out.c - y).squaredNorm() / out.dof;
  return true;
}
}  // namespace

Correction fit_correction(const std::vector<FidelityPoint>& grid) {
  Correction r;
  std::vector<const FidelityPoint*> use;
  for (const auto& p : grid) {
    if (std::isnan(p.expensive_mg_per_g)) continue;
    char buf[160];
    if (!(p.expensive_mg_per_g > 0) || !(p.cheap_mg_per_g > 0)) {
      std::snprintf(buf, sizeof buf, "%g deg, %g m/s: rate %g (expensive) / %g (cheap), ln of the ratio undefined",
                    p.angle_deg, p.velocity_m_s, p.expensive_mg_per_g, p.cheap_mg_per_g);
      r.left_out.push_back(buf);
      continue;
    }
    use.push_back(&p);
  }
  r.points = static_cast<int>(use.size());
  Ls ls;
  if (use.size() < 4 || !solve(use, ls)) {
    r.why_not = "needs 4 expensive points with a positive rate in both tiers that separate angle and speed; has " +
                std::to_string(use.size());
    return r;
  }
  r.fitted = true;
  r.dof = ls.dof;
  const double t = student_t_quantile(0.975, ls.dof);
  for (int k = 0; k < 3; ++k) {
    const double se = std::sqrt(ls.s2 * ls.xtx_inv(k, k));
    r.c[k] = ls.c(k);
    r.ci95_low[k] = ls.c(k) - t * se;
    r.ci95_high[k] = ls.c(k) + t * se;
  }
  double ss = 0;
  for (const auto* p : use) {
    const double e = std::log(p->expensive_mg_per_g / p->cheap_mg_per_g) - row(*p).dot(ls.c);
    ss += e * e;
  }
  r.rms_ln_residual = std::sqrt(ss / use.size());
  for (const auto& p : grid) {
    const Eigen::RowVector3d x0 = row(p);
    const double f = x0.dot(ls.c);
    const double half = t * std::sqrt(ls.s2 * (1.0 + x0 * ls.xtx_inv * x0.transpose()));
    r.corrected.push_back(p.cheap_mg_per_g * std::exp(f));
    r.low.push_back(p.cheap_mg_per_g * std::exp(f - half));
    r.high.push_back(p.cheap_mg_per_g * std::exp(f + half));
  }
  // Leave one out: predict each from the others (with 3 left, an exact fit).
  for (std::size_t i = 0; i < use.size(); ++i) {
    std::vector<const FidelityPoint*> rest;
    for (std::size_t j = 0; j < use.size(); ++j)
      if (j != i) rest.push_back(use[j]);
    Ls without;
    const FidelityPoint& p = *use[i];
    if (!solve(rest, without)) {
      r.loo.push_back({p.angle_deg, p.velocity_m_s, p.expensive_mg_per_g, kNaN, kNaN});
      continue;
    }
    const double pred = p.cheap_mg_per_g * std::exp(row(p).dot(without.c));
    r.loo.push_back({p.angle_deg, p.velocity_m_s, p.expensive_mg_per_g, pred, std::log(p.expensive_mg_per_g / pred)});
  }
  return r;
}

}  // namespace erosion
