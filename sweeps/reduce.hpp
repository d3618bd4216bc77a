#pragma once
// Reductions of a sweep: per case, the erosion rate as the least-squares
// slope of cumulative target mass loss [mg] against cumulative impacting mass
// [g] (the reference study's Fig. 4); per sweep, the angle x velocity table
// and the velocity exponent N of E ~ V^N per angle and over all angles.
#include <optional>
#include <string>
#include <vector>

#include "api/case_result.hpp"
#include "sweeps/steady_state.hpp"
#include "sweeps/sweep_spec.hpp"

namespace erosion {

// Cumulative removed mass after each impact [mg]: failed (eroded) mass, plus
// the intact fragments off the target unless the spec chose "failed".
std::vector<double> removed_mass_mg(const CaseResult& r, RemovedMass measure = RemovedMass::failed_and_detached);

// NaN unless the case is ok and has >= 2 impacts.
double erosion_rate_mg_per_g(const CaseResult& r, RemovedMass measure = RemovedMass::failed_and_detached);

// Empty unless the case is ok and has >= kMinSteadyImpacts impacts.
std::optional<SteadyState> case_steady_state(const CaseResult& r, RemovedMass measure);

// Warnings a case carries into its status line and summary.json: today one,
// FE hourglass dissipation above kHourglassWarnRatio of the FE internal energy.
constexpr double kHourglassWarnRatio = kHourglassWarningRatio;  // api/case_result.hpp
std::vector<std::string> case_warnings(const CaseResult& r);

struct RateTable {
  std::vector<double> angles_deg, velocities_m_s;
  std::vector<double> values;  // row-major, rows = angles; NaN = missing / not ok
  double at(std::size_t ia, std::size_t iv) const { return values[ia * velocities_m_s.size() + iv]; }
};

// Grid points a fit did not use, by reason. A log-log fit can use only finite
// positive rates.
struct LeftOut {
  int zero_rate = 0;       // rate 0: no mass lost (ln 0 undefined)
  int not_computed = 0;    // no rate: the case failed or went unstable (NaN)
  int alone_at_angle = 0;  // pooled fit only: the one positive rate of its angle (no within-angle slope)
  int unresolved = 0;      // steady rates: one particle is more than 5 % of the loss per impact
  int not_steady = 0;      // steady rates: the rate was still moving
  int total() const { return zero_rate + not_computed + alone_at_angle + unresolved + not_steady; }
};

// One rate of a fit: a grid point's, or one replicate's of it.
enum class Usable { yes, zero_rate, not_computed, unresolved, not_steady };
Usable usable_rate(double e);  // yes, zero_rate or not_computed
struct RateSample {
  std::size_t angle_index = 0;
  double velocity_m_s = 0, rate_mg_per_g = 0;
  Usable use = Usable::yes;
};

struct AnglePrefactor {
  double angle_deg = 0;
  double prefactor_mg_per_g = 0;  // k in E = k V^N with V in m/s: the fitted rate at V = 1 m/s
};

struct ExponentFit {
  std::optional<double> angle_deg;  // empty: the fit over all angles
  int points = 0;                   // points used
  LeftOut left_out;                 // grid points of the fit's angle(s) not used, by reason
  double N = 0, ci95_low = 0, ci95_high = 0, r2 = 0;  // CI NaN when dof < 1
  int dof = 0;                                        // residual degrees of freedom of the CI
  // k of E = k V^N [mg/g at V = 1 m/s]: one entry for a per-angle fit, one per
  // angle in the fit for the pooled fit (common N, own k per angle).
  std::vector<AnglePrefactor> prefactors;
  bool some_left_out() const { return left_out.total() > 0; }
  bool has_interval() const { return dof >= 1; }
};

// Log-log fit over the velocities with a positive rate; needs >= 2 points.
std::optional<ExponentFit> fit_exponent(const std::vector<double>& v, const std::vector<double>& e);
std::vector<ExponentFit> fit_table(const RateTable& t);  // per angle, then the pooled fit (last)
// The same over samples, several per grid point allowed (replicates: their
// scatter enters the residual and so the interval).
std::vector<ExponentFit> fit_samples(const std::vector<double>& angles_deg, const std::vector<RateSample>& samples);
// Pooled fit: one common N, one prefactor per angle (within-angle regression).
std::optional<ExponentFit> fit_pooled(const RateTable& t);

// The one-line caveat that belongs next to a fit's N, empty if none: a fit on
// 2 points (no interval, R^2 = 1 by construction) or any fit without an interval.
std::string fit_caveat(double N, int points, bool has_interval);

}  // namespace erosion
