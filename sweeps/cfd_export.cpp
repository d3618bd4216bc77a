#include "sweeps/cfd_export.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include "core/input_error.hpp"
#include "sweeps/stats.hpp"

namespace erosion {

using nlohmann::json;

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kDeg = M_PI / 180.0;

// Ordinary least squares y = X beta with the covariance of beta.
struct Ols {
  Eigen::VectorXd beta, fitted;
  Eigen::MatrixXd cov;
  int dof = 0;
  double t = kNaN;  // two-sided 95 % Student t on dof
};

Ols least_squares(const Eigen::MatrixXd& x, const Eigen::VectorXd& y, const std::string& model, const char* what) {
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(x);
  if (qr.rank() < x.cols())
    throw InputError("--model " + model, std::string("the study's points cannot determine the fit: ") + what);
  Ols o;
  o.beta = qr.solve(y);
  o.fitted = x * o.beta;
  o.dof = static_cast<int>(x.rows() - x.cols());
  const double sse = (y - o.fitted).squaredNorm();
  const Eigen::MatrixXd xtx_inv = (x.transpose() * x).inverse();
  o.cov = xtx_inv * (o.dof > 0 ? sse / o.dof : kNaN);
  if (o.dof >= 1) o.t = student_t_quantile(0.975, o.dof);
  return o;
}

Coefficient coefficient(const std::string& name, const std::string& unit, double value, double se, double t) {
  return {name, unit, value, value - t * se, value + t * se};
}
// A coefficient fitted in ln: its interval is exp of the ln interval.
Coefficient log_coefficient(const std::string& name, const std::string& unit, double ln_value, double se, double t) {
  return {name, unit, std::exp(ln_value), std::exp(ln_value - t * se), std::exp(ln_value + t * se)};
}

void fill_residuals(ExportFit& f, const std::vector<RatePoint>& p, const Eigen::VectorXd& ln_fitted) {
  double ss = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double r = std::log(p[i].rate_mg_per_g) - ln_fitted(i);
    f.residuals.push_back({p[i].angle_deg, p[i].velocity_m_s, p[i].rate_mg_per_g, std::exp(ln_fitted(i)), r});
    ss += r * r;
  }
  f.rms_ln_residual = p.empty() ? kNaN : std::sqrt(ss / p.size());
}

std::string g(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", x);
  return buf;
}

void need(bool ok, const std::string& model, const std::string& why) {
  if (!ok) throw InputError("--model " + model, why);
}

// Fluent: ln E = ln C_a + b ln V with one C_a per angle; f(a) = C_a / max C_a.
ExportFit fit_fluent(const std::vector<RatePoint>& p) {
  std::map<double, int> angle_index;
  std::set<double> speeds;
  for (const auto& x : p) {
    angle_index.emplace(x.angle_deg, 0);
    speeds.insert(x.velocity_m_s);
  }
  need(speeds.size() >= 2, "fluent", "needs positive rates at two speeds or more (for b)");
  int k = 0;
  for (auto& [a, i] : angle_index) i = k++;
  const int na = k;
  need(static_cast<int>(p.size()) >= na + 2, "fluent",
       "needs at least " + std::to_string(na + 2) + " positive rates (one ln C per angle, b, and one degree of freedom); has " +
           std::to_string(p.size()));
  Eigen::MatrixXd x = Eigen::MatrixXd::Zero(p.size(), na + 1);
  Eigen::VectorXd y(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    x(i, angle_index[p[i].angle_deg]) = 1.0;
    x(i, na) = std::log(p[i].velocity_m_s);
    y(i) = std::log(p[i].rate_mg_per_g);
  }
  const Ols o = least_squares(x, y, "fluent", "every angle needs a rate, and b needs two speeds at one angle");
  ExportFit f;
  f.model = ExportModel::fluent;
  f.dof = o.dof;
  f.form = "R = C f(alpha) V^b per unit particle mass flux [kg/kg]: V in m/s, f piecewise linear in alpha, max f = 1";
  int top = 0;
  for (int a = 1; a < na; ++a)
    if (o.beta(a) > o.beta(top)) top = a;
  // C in kg/kg/(m/s)^b: the rate at 1 m/s of the angle of the largest rate (mg/g = 1e-3 kg/kg).
  f.coefficients.push_back(log_coefficient("C", "kg/kg/(m/s)^b", o.beta(top) + std::log(1e-3),
                                           std::sqrt(o.cov(top, top)), o.t));
  f.coefficients.push_back(coefficient("b", "1", o.beta(na), std::sqrt(o.cov(na, na)), o.t));
  for (const auto& [angle, a] : angle_index) {
    // ln f(a) = beta_a - beta_top: its variance from the covariance of the two.
    const double v = a == top ? 0.0 : o.cov(a, a) + o.cov(top, top) - 2 * o.cov(a, top);
    f.coefficients.push_back(log_coefficient("f(" + g(angle) + " deg)", "1", o.beta(a) - o.beta(top),
                                             std::sqrt(std::max(v, 0.0)), o.t));
  }
  fill_residuals(f, p, o.fitted);
  return f;
}

// Oka: ln E = ln K + k2 ln V + n1 ln sin a + n2 ln(1 + Hv (1 - sin a)).
ExportFit fit_oka(const std::vector<RatePoint>& p, double hv_gpa) {
  need(hv_gpa > 0, "oka", "needs the target's Vickers hardness: the material file has no hardness block");
  std::set<double> angles, speeds;
  for (const auto& x : p) {
    angles.insert(x.angle_deg);
    speeds.insert(x.velocity_m_s);
  }
  need(angles.size() >= 3, "oka", "needs positive rates at three angles or more (for n1 and n2)");
  need(speeds.size() >= 2, "oka", "needs positive rates at two speeds or more (for k2)");
  need(p.size() >= 5, "oka", "needs at least 5 positive rates (4 coefficients and one degree of freedom)");
  Eigen::MatrixXd x(p.size(), 4);
  Eigen::VectorXd y(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double s = std::sin(p[i].angle_deg * kDeg);
    x(i, 0) = 1.0;
    x(i, 1) = std::log(p[i].velocity_m_s);
    x(i, 2) = std::log(s);
    x(i, 3) = std::log(1.0 + hv_gpa * (1.0 - s));
    y(i) = std::log(p[i].rate_mg_per_g);
  }
  const Ols o = least_squares(x, y, "oka", "the angles do not separate n1 from n2");
  ExportFit f;
  f.model = ExportModel::oka;
  f.dof = o.dof;
  f.form = "E(alpha) = g(alpha) E90, g = (sin alpha)^n1 (1 + Hv (1 - sin alpha))^n2, E90 = K V^k2 [mg/g]: V in m/s, Hv = " +
           g(hv_gpa) + " GPa";
  f.coefficients.push_back(log_coefficient("K", "mg/g/(m/s)^k2", o.beta(0), std::sqrt(o.cov(0, 0)), o.t));
  f.coefficients.push_back(coefficient("k2", "1", o.beta(1), std::sqrt(o.cov(1, 1)), o.t));
  f.coefficients.push_back(coefficient("n1", "1", o.beta(2), std::sqrt(o.cov(2, 2)), o.t));
  f.coefficients.push_back(coefficient("n2", "1", o.beta(3), std::sqrt(o.cov(3, 3)), o.t));
  f.coefficients.push_back({"Hv", "GPa", hv_gpa, hv_gpa, hv_gpa});
  // Fluent's Oka form takes E90 at a reference speed (and diameter): the study's top speed.
  double v_ref = 0;
  for (const auto& x : p) v_ref = std::max(v_ref, x.velocity_m_s);
  const double l = std::log(v_ref);
  const double var = o.cov(0, 0) + l * l * o.cov(1, 1) + 2 * l * o.cov(0, 1);
  f.coefficients.push_back(log_coefficient("E90 at V_ref = " + g(v_ref) + " m/s", "kg/kg",
                                           o.beta(0) + o.beta(1) * l + std::log(1e-3), std::sqrt(std::max(var, 0.0)), o.t));
  fill_residuals(f, p, o.fitted);
  return f;
}

double finnie_f(double angle_deg) {
  const double a = angle_deg * kDeg;
  return std::tan(a) <= 1.0 / 3.0 ? std::sin(2 * a) - 3 * std::sin(a) * std::sin(a) : std::cos(a) * std::cos(a) / 3.0;
}

ExportFit fit_finnie(const std::vector<RatePoint>& p, std::vector<LeftOutPoint>& left_out) {
  std::vector<RatePoint> usable;
  for (const auto& x : p) {
    if (finnie_f(x.angle_deg) > 1e-12) usable.push_back(x);
    else left_out.push_back({x.case_id, x.angle_deg, x.velocity_m_s, "Finnie's f(alpha) is 0 here (no cutting at 90 deg)"});
  }
  need(usable.size() >= 2, "finnie", "needs at least 2 positive rates below 90 deg (K and one degree of freedom)");
  Eigen::MatrixXd x = Eigen::MatrixXd::Ones(usable.size(), 1);
  Eigen::VectorXd y(usable.size());
  for (std::size_t i = 0; i < usable.size(); ++i)
    y(i) = std::log(usable[i].rate_mg_per_g) - 2 * std::log(usable[i].velocity_m_s) - std::log(finnie_f(usable[i].angle_deg));
  const Ols o = least_squares(x, y, "finnie", "no point");
  ExportFit f;
  f.model = ExportModel::finnie;
  f.dof = o.dof;
  f.form = "E = K V^2 f(alpha), f = sin 2alpha - 3 sin^2 alpha (tan alpha <= 1/3), cos^2 alpha / 3 beyond [mg/g]: V in m/s";
  f.coefficients.push_back(log_coefficient("K", "mg/g/(m/s)^2", o.beta(0), std::sqrt(o.cov(0, 0)), o.t));
  Eigen::VectorXd ln_fit(usable.size());
  for (std::size_t i = 0; i < usable.size(); ++i)
    ln_fit(i) = o.beta(0) + 2 * std::log(usable[i].velocity_m_s) + std::log(finnie_f(usable[i].angle_deg));
  fill_residuals(f, usable, ln_fit);
  return f;
}

json coefficient_json(const Coefficient& c) {
  auto num = [](double x) { return std::isfinite(x) ? json(x) : json(nullptr); };
  return {{"name", c.name}, {"value", num(c.value)}, {"ci95_low", num(c.ci95_low)}, {"ci95_high", num(c.ci95_high)},
          {"unit", c.unit}};
}
}  // namespace

bool export_model_from_name(const std::string& name, ExportModel& out) {
  for (ExportModel m : {ExportModel::fluent, ExportModel::oka, ExportModel::finnie, ExportModel::generic})
    if (name == export_model_name(m)) {
      out = m;
      return true;
    }
  return false;
}

const char* export_model_name(ExportModel m) {
  switch (m) {
    case ExportModel::fluent: return "fluent";
    case ExportModel::oka: return "oka";
    case ExportModel::finnie: return "finnie";
    case ExportModel::generic: return "generic";
  }
  return "?";
}

ExportFit fit_export(ExportModel model, const std::vector<RatePoint>& points, double vickers_gpa) {
  ExportFit f;
  std::vector<LeftOutPoint> more;
  switch (model) {
    case ExportModel::fluent: f = fit_fluent(points); break;
    case ExportModel::oka: f = fit_oka(points, vickers_gpa); break;
    case ExportModel::finnie: f = fit_finnie(points, more); break;
    case ExportModel::generic:
      f.model = model;
      f.form = "the table of erosion rates E [mg/g] (mg of target per g of erodent) by angle and speed";
      for (const auto& p : points) f.residuals.push_back({p.angle_deg, p.velocity_m_s, p.rate_mg_per_g, kNaN, kNaN});
      break;
  }
  f.left_out.insert(f.left_out.end(), more.begin(), more.end());
  return f;
}

std::vector<RatePoint> summary_rate_points(const json& summary, RateSource source, std::vector<LeftOutPoint>& left_out,
                                           bool keep_zero) {
  std::vector<RatePoint> out;
  for (const auto& c : summary.at("cases")) {
    const std::string id = c.at("id");
    const double a = c.at("angle_deg"), v = c.at("velocity_m_s");
    auto leave = [&](const std::string& why) { left_out.push_back({id, a, v, why}); };
    double rate = kNaN;
    if (source == RateSource::steady_state) {
      const json& st = c.value("steady_state", json(nullptr));
      if (st.is_null()) { leave("no steady-state measure (case " + c.value("status", std::string("?")) + ")"); continue; }
      if (st.at("status") != "steady") { leave(st.at("status").get<std::string>() + ": " + st.value("reason", json("")).dump()); continue; }
      rate = st.at("rate_mg_per_g");
    } else {
      const json& r = c.at("erosion_rate_mg_per_g");
      if (r.is_null()) { leave("no rate (case " + c.value("status", std::string("?")) + ")"); continue; }
      rate = r;
    }
    if (!(rate > 0) && !(keep_zero && rate == 0)) { leave("rate " + g(rate) + ": ln E undefined"); continue; }
    out.push_back({id, a, v, rate});
  }
  return out;
}

json export_json(const json& summary, RateSource source, const ExportFit& f) {
  const json& spec = summary.at("spec");
  const json& mat = spec.at("target").at("material");
  json coefficients = json::array(), residuals = json::array(), left = json::array();
  for (const auto& c : f.coefficients) coefficients.push_back(coefficient_json(c));
  auto num = [](double x) { return std::isfinite(x) ? json(x) : json(nullptr); };
  for (const auto& r : f.residuals)
    residuals.push_back({{"angle_deg", r.angle_deg}, {"velocity_m_s", r.velocity_m_s},
                         {"measured_mg_per_g", r.measured_mg_per_g}, {"fitted_mg_per_g", num(r.fitted_mg_per_g)},
                         {"ln_residual", num(r.ln_residual)}});
  for (const auto& l : f.left_out)
    left.push_back({{"case", l.case_id}, {"angle_deg", l.angle_deg}, {"velocity_m_s", l.velocity_m_s}, {"reason", l.reason}});
  json e = {{"format", "erosion-export/1"},
            {"model", export_model_name(f.model)},
            {"form", f.form},
            {"coefficients", coefficients},
            {"dof", f.dof},
            {"rms_ln_residual", num(f.rms_ln_residual)},
            {"points", residuals},
            {"left_out", left},
            {"applies_to",
             {{"study", summary.at("name")},
              {"code_version", summary.at("code_version")},
              {"tier", summary.at("tier")},
              {"target", mat.value("name", std::string("inline material"))},
              {"erodent", spec.at("erodent")},
              {"rates", source == RateSource::steady_state ? "steady-state rates of every steady replicate"
                                                           : "five-impact (least-squares slope) rates of every case"},
              {"mass_loss_measure", summary.at("mass_loss_measure")},
              {"angles_deg", summary.at("erosion_rate_table").at("angles_deg")},
              {"velocities_m_s", summary.at("erosion_rate_table").at("velocities_m_s")},
              {"units", "E in mg of target per g of erodent (1 mg/g = 1e-3 kg/kg); V in m/s; angles from the surface"}}}};
  return e;
}

std::string export_text(const json& e) {
  std::ostringstream o;
  const json& ctx = e.at("applies_to");
  o << "Export for " << e.at("model").get<std::string>() << ": " << e.at("form").get<std::string>() << "\n"
    << "Applies to: study " << ctx.at("study").get<std::string>() << " (" << ctx.at("code_version").get<std::string>()
    << ", tier " << ctx.at("tier").get<std::string>() << "), target " << ctx.at("target").get<std::string>()
    << ", erodent " << ctx.at("erodent").dump() << ",\n  " << ctx.at("rates").get<std::string>()
    << "; angles " << ctx.at("angles_deg").dump() << " deg, speeds " << ctx.at("velocities_m_s").dump()
    << " m/s; " << ctx.at("units").get<std::string>() << ".\n";
  auto cell = [](const json& x) { return x.is_null() ? std::string("-") : g(x.get<double>()); };
  if (!e.at("coefficients").empty()) {
    o << "\n| coefficient | value | 95 % interval | unit |\n|---|---|---|---|\n";
    for (const auto& c : e.at("coefficients"))
      o << "| " << c.at("name").get<std::string>() << " | " << cell(c.at("value")) << " | [" << cell(c.at("ci95_low"))
        << ", " << cell(c.at("ci95_high")) << "] | " << c.at("unit").get<std::string>() << " |\n";
    o << "\nResidual degrees of freedom " << e.at("dof").get<int>() << "; rms residual in ln E "
      << cell(e.at("rms_ln_residual")) << ".\n";
  }
  o << "\n| angle (deg) | V (m/s) | measured (mg/g) | fitted (mg/g) | ln residual |\n|---|---|---|---|---|\n";
  for (const auto& r : e.at("points"))
    o << "| " << g(r.at("angle_deg")) << " | " << g(r.at("velocity_m_s")) << " | " << cell(r.at("measured_mg_per_g"))
      << " | " << cell(r.at("fitted_mg_per_g")) << " | " << cell(r.at("ln_residual")) << " |\n";
  if (!e.at("left_out").empty()) {
    o << "\nLeft out of the fit (" << e.at("left_out").size() << "):\n";
    for (const auto& l : e.at("left_out"))
      o << "- " << l.at("case").get<std::string>() << ": " << l.at("reason").get<std::string>() << "\n";
  }
  return o.str();
}

std::string export_csv(const json& e) {
  std::ostringstream o;
  auto cell = [](const json& x) { return x.is_null() ? std::string() : g(x.get<double>()); };
  o << "kind,name,angle_deg,velocity_m_s,value,ci95_low,ci95_high,fitted,ln_residual,unit\n";
  for (const auto& c : e.at("coefficients"))
    o << "coefficient," << c.at("name").get<std::string>() << ",,," << cell(c.at("value")) << ","
      << cell(c.at("ci95_low")) << "," << cell(c.at("ci95_high")) << ",,," << c.at("unit").get<std::string>() << "\n";
  for (const auto& r : e.at("points"))
    o << "point,," << g(r.at("angle_deg")) << "," << g(r.at("velocity_m_s")) << "," << cell(r.at("measured_mg_per_g"))
      << ",,," << cell(r.at("fitted_mg_per_g")) << "," << cell(r.at("ln_residual")) << ",mg/g\n";
  return o.str();
}

}  // namespace erosion
