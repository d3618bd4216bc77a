#pragma once
// The study's erosion rates fitted to the forms that CFD erosion models take,
// so that a CFD user types coefficients, not a table (issue 26):
//   fluent   R = C f(alpha) V^b (ANSYS Fluent's generic erosion model, per
//            kg of particles): b the common velocity exponent, f piecewise
//            linear at the study's angles, normalised to its maximum, C in
//            kg/kg / (m/s)^b. Least squares of ln E on one indicator per
//            angle and ln V.
//   oka      E = K V^k2 (sin a)^n1 (1 + Hv (1 - sin a))^n2 (Oka, Okamura &
//            Yoshida, Wear 259, 2005; Hv the target's Vickers hardness in
//            GPa, from the material file): linear least squares in ln E of
//            ln K, k2, n1, n2.
//   finnie   E = K V^2 f(a), f = sin 2a - 3 sin^2 a for tan a <= 1/3, else
//            cos^2 a / 3 (Finnie, Wear 3, 1960): K the geometric mean of
//            E / (V^2 f); points where f = 0 (90 deg) cannot enter.
//   generic  the table itself, with its units.
// Every coefficient has a 95 % interval from the fit's covariance (Student t
// on the residual degrees of freedom); every point its residual in ln E.
// Rates of 0 or without a measure cannot enter a log fit: they are listed.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace erosion {

enum class ExportModel { fluent, oka, finnie, generic };
bool export_model_from_name(const std::string& name, ExportModel& out);
const char* export_model_name(ExportModel m);

enum class RateSource { five_impact, steady_state };

struct RatePoint {
  std::string case_id;
  double angle_deg = 0, velocity_m_s = 0, rate_mg_per_g = 0;
};

struct LeftOutPoint {
  std::string case_id;
  double angle_deg = 0, velocity_m_s = 0;
  std::string reason;
};

struct Coefficient {
  std::string name, unit;
  double value = 0, ci95_low = 0, ci95_high = 0;  // NaN bounds: no degrees of freedom left
};

struct Residual {
  double angle_deg = 0, velocity_m_s = 0, measured_mg_per_g = 0, fitted_mg_per_g = 0;
  double ln_residual = 0;  // ln measured - ln fitted
};

struct ExportFit {
  ExportModel model = ExportModel::generic;
  std::string form;                      // the equation, with units
  std::vector<Coefficient> coefficients;
  std::vector<Residual> residuals;
  std::vector<LeftOutPoint> left_out;
  int dof = 0;
  double rms_ln_residual = 0;
};

// The fit; throws InputError (pointer = the model) when the points cannot
// determine it, naming why (too few points, angles or speeds).
ExportFit fit_export(ExportModel model, const std::vector<RatePoint>& points, double vickers_gpa = 0);

// The rates of a summary.json, with the points that cannot enter a log fit.
// keep_zero: zero rates are points too (the generic table), not left out.
std::vector<RatePoint> summary_rate_points(const nlohmann::json& summary, RateSource source,
                                           std::vector<LeftOutPoint>& left_out, bool keep_zero = false);

// The whole export as JSON: the fit, the context it belongs to (study, code
// version, target, erodent, rate measure, units) and, for generic, the table.
nlohmann::json export_json(const nlohmann::json& summary, RateSource source, const ExportFit& fit);
std::string export_text(const nlohmann::json& e);  // a readable report of export_json
std::string export_csv(const nlohmann::json& e);   // one row per coefficient and per point

}  // namespace erosion
