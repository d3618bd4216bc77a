#pragma once
// Multi-fidelity correction: a cheap tier run at every grid point, the
// expensive tier at a few, and the multiplicative correction that maps one
// onto the other,
//   ln(E_expensive / E_cheap) = c0 + c1 angle_deg + c2 ln V,
// by least squares over the expensive points with a positive rate in both
// tiers (Kennedy & O'Hagan, Biometrika 87, 2000, use an additive
// discrepancy; here it is multiplicative, so linear in ln E). Each predicted
// point gets the 95 % prediction interval of the regression, exp of
// x0'c +- t(n - 3) s sqrt(1 + x0'(X'X)^-1 x0); each expensive point the
// leave-one-out error ln(measured / predicted without it).
#include <string>
#include <vector>

namespace erosion {

struct FidelityPoint {
  double angle_deg = 0, velocity_m_s = 0;
  double cheap_mg_per_g = 0;
  double expensive_mg_per_g = 0;  // NaN where the expensive tier did not run
};

struct LeaveOneOut {
  double angle_deg = 0, velocity_m_s = 0, measured_mg_per_g = 0, predicted_mg_per_g = 0, ln_error = 0;
};

struct Correction {
  bool fitted = false;
  std::string why_not;                // when not fitted
  double c[3] = {0, 0, 0};            // c0, c1 [1/deg], c2
  double ci95_low[3] = {0, 0, 0}, ci95_high[3] = {0, 0, 0};  // NaN without degrees of freedom
  int points = 0, dof = 0;
  double rms_ln_residual = 0;
  std::vector<LeaveOneOut> loo;
  std::vector<std::string> left_out;  // expensive points that cannot enter, with why
  // Per grid point (the order of the input): the corrected rate and its interval.
  std::vector<double> corrected, low, high;
};

Correction fit_correction(const std::vector<FidelityPoint>& grid);

}  // namespace erosion
