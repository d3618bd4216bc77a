#include "sweeps/report.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace erosion {

using nlohmann::json;

json read_summary(const std::string& dir) {
  const auto path = std::filesystem::path(dir) / "summary.json";
  std::ifstream in(path);
  if (!in) throw std::runtime_error("no summary at " + path.string() + " (run `erosion run` first)");
  return json::parse(in);
}

namespace {

std::string cell(const json& v, const char* fmt = "%.4g") {
  if (v.is_null()) return "-";
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v.get<double>());
  return buf;
}

std::string table_block(const json& t, const std::string& title, const std::string& format) {
  std::ostringstream o;
  const auto& ang = t["angles_deg"];
  const auto& vel = t["velocities_m_s"];
  const auto& val = t["values_mg_per_g"];
  if (format == "csv") {
    o << "angle_deg";
    for (const auto& v : vel) o << ",v" << cell(v, "%g") << "_mg_per_g";
    o << "\n";
    for (std::size_t i = 0; i < ang.size(); ++i) {
      o << cell(ang[i], "%g");
      for (const auto& x : val[i]) o << "," << (x.is_null() ? "" : cell(x, "%.9g"));
      o << "\n";
    }
    return o.str();
  }
  o << "\n" << title << "\n\n| angle (deg) |";
  for (const auto& v : vel) o << " " << cell(v, "%g") << " m/s |";
  o << "\n|---|";
  for (std::size_t i = 0; i < vel.size(); ++i) o << "---|";
  o << "\n";
  int zero = 0, missing = 0, cells = 0;
  for (std::size_t i = 0; i < ang.size(); ++i) {
    o << "| " << cell(ang[i], "%g") << " |";
    for (const auto& x : val[i]) {
      o << " " << cell(x) << " |";
      ++cells;
      if (x.is_null()) ++missing;
      else if (x.get<double>() == 0) ++zero;
    }
    o << "\n";
  }
  if (zero == 0 && missing == 0)
    o << "\n" << (cells == 1 ? std::string("The one cell has") : "All " + std::to_string(cells) + " cells have")
      << " a positive rate.\n";
  else
    o << "\n" << zero << " of " << cells << " cells zero (no mass lost), " << missing << " not computed"
      << " (\"-\": case failed or unstable); the velocity fits leave both out.\n";
  return o.str();
}

std::string left_out_text(const json& f) {
  if (!f.contains("points_left_out")) return "-";  // a summary written before the count existed
  const json& l = f["points_left_out"];
  std::string t;
  auto add = [&](const char* key, const char* what) {
    const int k = l.value(key, 0);
    if (k > 0) t += (t.empty() ? "" : ", ") + std::to_string(k) + " " + what;
  };
  add("zero_rate", "zero");
  add("not_computed", "not computed");
  add("alone_at_angle", "alone at angle");
  add("unresolved", "unresolved");
  add("not_steady", "not steady");
  return t.empty() ? "none" : t;
}

// The steady-state table (md): rate [low, high] (replicates; statuses) per cell.
std::string steady_block(const json& t) {
  std::ostringstream o;
  o << "\nSteady-state erosion rate (mg/g): mean over replicates [95 % t interval] (replicates: statuses)\n\n"
    << "| angle (deg) |";
  for (const auto& v : t["velocities_m_s"]) o << " " << cell(v, "%g") << " m/s |";
  o << "\n|---|";
  for (std::size_t i = 0; i < t["velocities_m_s"].size(); ++i) o << "---|";
  o << "\n";
  for (std::size_t i = 0; i < t["angles_deg"].size(); ++i) {
    o << "| " << cell(t["angles_deg"][i], "%g") << " |";
    for (std::size_t j = 0; j < t["velocities_m_s"].size(); ++j)
      o << " " << cell(t["rate_mg_per_g"][i][j]) << " [" << cell(t["ci95_low"][i][j], "%.3g") << ", "
        << cell(t["ci95_high"][i][j], "%.3g") << "] (" << t["status"][i][j].get<std::string>() << ") |";
    o << "\n";
  }
  o << "\nRule: " << t["rule"].get<std::string>() << ".\n";
  return o.str();
}

}  // namespace

std::string format_table(const json& s, const std::string& format) {
  if (format == "json") {
    json out = {{"erosion_rate_table", s["erosion_rate_table"]}, {"tier", s["tier"]}};
    for (auto it = s["comparison"].begin(); it != s["comparison"].end(); ++it)
      out["comparison"][it.key()] = (*it)["erosion_rate_table"];
    return out.dump(2) + "\n";
  }
  std::string out = table_block(s["erosion_rate_table"],
                                "Erosion rate (mg/g), tier " + s["tier"].get<std::string>() + " — " +
                                    s["mass_loss_measure"].get<std::string>(),
                                format);
  const bool multi = s.contains("multi_fidelity") && !s["multi_fidelity"].is_null();
  if (multi)  // the cells the expensive tier did not run are not failures
    for (const std::string from = "(\"-\": case failed or unstable)";;) {
      const std::size_t at = out.find(from);
      if (at == std::string::npos) break;
      out.replace(at, from.size(), "(\"-\": not an expensive point, or the case failed)");
    }
  if (format == "md") {
    if (s.contains("steady_state") && !s["steady_state"].is_null()) out += steady_block(s["steady_state"]);
    if (s.contains("multi_fidelity") && !s["multi_fidelity"].is_null()) {
      const json& m = s["multi_fidelity"];
      if (m["fitted"].get<bool>()) {
        const json t = {{"angles_deg", m["angles_deg"]}, {"velocities_m_s", m["velocities_m_s"]},
                        {"values_mg_per_g", m["corrected_mg_per_g"]}};
        out += table_block(t, "Erosion rate (mg/g), " + m["cheap_tier"].get<std::string>() + " corrected by " +
                                  m["expensive_tier"].get<std::string>() + " at its points (multi_fidelity in summary.json: "
                                  "intervals, leave-one-out errors)", format);
      } else {
        out += "\nNo multi-fidelity correction: " + m["why_not"].get<std::string>() + ".\n";
      }
    }
    for (auto it = s["comparison"].begin(); it != s["comparison"].end(); ++it)
      out += table_block((*it)["erosion_rate_table"], "Erosion rate (mg/g), " + it.key() + " (closed form)", format);
  }
  return out;
}

std::string format_fits(const json& s) {
  std::ostringstream o;
  auto block = [&](const json& fits, const json& table, const std::string& title) {
    o << "\n" << title << "\n\n";
    if (!fits.empty())
      o << "| angle (deg) | N | 95% CI | R^2 | points | left out | k (mg/g at 1 m/s) | caveat |\n"
        << "|---|---|---|---|---|---|---|---|\n";
    bool any_left_out = false;
    std::vector<double> fitted;
    for (const auto& f : fits) {
      const bool pooled = f["angle_deg"].is_null();
      if (!pooled) fitted.push_back(f["angle_deg"].get<double>());
      any_left_out = any_left_out || f.value("some_left_out", false);
      const json caveat = f.value("caveat", json(nullptr));
      o << "| " << (pooled ? std::string("all (common N)") : cell(f["angle_deg"], "%g")) << " | "
        << cell(f["N"], "%.3f") << " | [" << cell(f["ci95_low"], "%.3f") << ", " << cell(f["ci95_high"], "%.3f")
        << "] | " << cell(f["r2"], "%.4f") << " | " << f["points"].get<int>() << " | " << left_out_text(f) << " | "
        << (pooled ? std::string("one per angle") : cell(f.value("prefactor_mg_per_g_at_1_m_s", json(nullptr)), "%.4g"))
        << " | " << (caveat.is_null() ? std::string("") : caveat.get<std::string>()) << " |\n";
    }
    if (any_left_out)
      o << "\nLeft out of the log-log fits: zero = rate 0 (no mass lost), not computed = the case failed or "
           "went unstable, alone at angle = the only positive rate of its angle (no slope within the angle).\n";
    std::string unfitted;
    for (const auto& a : table["angles_deg"]) {
      bool found = false;
      for (double x : fitted) found = found || x == a.get<double>();
      if (!found) unfitted += (unfitted.empty() ? "" : ", ") + cell(a, "%g");
    }
    if (!unfitted.empty()) o << "No fit at " << unfitted << " deg: fewer than 2 positive rates.\n";
  };
  block(s["velocity_exponent"], s["erosion_rate_table"],
        "Velocity exponent N (E = k V^N, V in m/s), tier " + s["tier"].get<std::string>());
  if (s.contains("steady_state") && !s["steady_state"].is_null()) {
    const json& t = s["steady_state"];
    json table = {{"angles_deg", t["angles_deg"]}};
    block(t["velocity_exponent"], table,
          "Velocity exponent N of the steady-state rates, through every steady replicate rate");
  }
  for (auto it = s["comparison"].begin(); it != s["comparison"].end(); ++it)
    block((*it)["velocity_exponent"], (*it)["erosion_rate_table"], "Velocity exponent N, " + it.key() + " (closed form)");
  return o.str();
}

}  // namespace erosion
