#include "sweeps/sweep_spec.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "core/input_error.hpp"
#include "sweeps/material_json.hpp"
#include "sweeps/material_search.hpp"
#include "sweeps/resolution_presets.hpp"
#include "sweeps/spec_rules.hpp"
#include "sweeps/spec_schema.hpp"

namespace erosion {

using nlohmann::json;
namespace fs = std::filesystem;

// Every function below maps a part of a spec that the schema has accepted:
// types and ranges hold, and a key left out takes the default of its
// struct (the schema's "default"s document the same values; a unit test
// keeps the two equal).
namespace {

MaterialData map_target(const json& target, const std::string& spec_dir) {
  const json& mat = target["material"];
  if (mat.is_string()) return find_material(mat.get<std::string>(), spec_dir, "/target/material");
  return material_from_json(mat, "/target/material");
}

ErodentSpec map_erodent(const json& e) {
  ErodentSpec out;
  out.diameter_m = e["diameter_m"].get<double>();
  out.density_kg_m3 = e["density_kg_m3"].get<double>();
  out.rigid = e.value("rigid", out.rigid);
  return out;
}

ImpactSpec map_impacts(const json& im) {
  ImpactSpec out;
  if (im.contains("count")) out.count = im["count"].get<int>();
  const std::string pattern = im.value("pattern", "same-point");
  if (pattern == "footprint") {
    out.pattern = ImpactPattern::footprint;
    out.footprint_radius_m = im["footprint_radius_m"].get<double>();
  }
  if (pattern == "patch") {
    out.pattern = ImpactPattern::patch;
    out.patch_side_m = im.value("patch_side_m", 0.0);
  }
  if (im.contains("seed")) out.seed = im["seed"].get<std::uint64_t>();
  return out;
}

RateOptions map_rate(const json& r) {
  RateOptions out;
  if (r.value("removed_mass", "failed+detached") == "failed") out.removed = RemovedMass::failed;
  out.steady_state = r.value("steady_state", out.steady_state);
  return out;
}

OdeParams map_ode(const json& p) {
  OdeParams o;
  o.constraint_factor = p.value("constraint_factor", o.constraint_factor);
  o.tabor_strain_coeff = p.value("tabor_strain_coeff", o.tabor_strain_coeff);
  o.lip_fraction_alpha = p.value("lip_fraction_alpha", o.lip_fraction_alpha);
  o.failure_triaxiality = p.value("failure_triaxiality", o.failure_triaxiality);
  o.relative_tolerance = p.value("relative_tolerance", o.relative_tolerance);
  return o;
}

// sph, fe and sph-fe: a resolution preset (fe, sph-fe) fills spacing_m,
// growth_ratio and wave_clearance; keys given beside it win.
void map_discrete(const json& p, ModelSpec& m) {
  SphParams& q = m.sph;
  FeParams& f = m.fe;
  const ResolutionPreset* preset = nullptr;
  if (p.contains("resolution")) {
    preset = find_resolution_preset(p["resolution"].get<std::string>());
    if (!preset) throw std::logic_error("the schema's resolutions and resolution_presets() differ");
  }
  q.spacing_m = p.value("spacing_m", preset ? preset->spacing_m : 0.0);
  q.block_half_width_m = p.value("block_half_width_m", 0.0);  // fe, sph-fe: 0 = planned
  q.block_depth_m = p.value("block_depth_m", 0.0);
  q.half_model = p.value("half_model", q.half_model);
  q.cfl = p.value("cfl", q.cfl);
  q.smoothing_ratio = p.value("smoothing_ratio", q.smoothing_ratio);
  q.artificial_stress = p.value("artificial_stress", q.artificial_stress);
  q.av_alpha = p.value("av_alpha", q.av_alpha);
  q.av_beta = p.value("av_beta", q.av_beta);
  q.end_time_factor = p.value("end_time_factor", q.end_time_factor);
  q.launch_gap_m = p.value("launch_gap_m", q.launch_gap_m);
  q.settle = p.value("settle", q.settle);
  q.settle_tolerance = p.value("settle_tolerance", q.settle_tolerance);
  q.settle_rate_per_s = p.value("settle_rate_per_s", q.settle_rate_per_s);
  q.settle_to_equilibrium = p.value("settle_until", q.settle_to_equilibrium ? "equilibrium" : "rest") == "equilibrium";
  q.heating = p.value("heating", q.heating);
  q.failure = p.value("failure", q.failure);
  q.failure_model = p.value("failure_model", std::string("jc")) == "crack-band" ? FailureModel::crack_band : FailureModel::jc;
  q.softening = p.value("softening", std::string("linear")) == "exponential" ? Softening::exponential : Softening::linear;
  q.fracture_energy_scale = p.value("fracture_energy_scale", q.fracture_energy_scale);
  q.friction_coefficient = p.value("friction_coefficient", q.friction_coefficient);
  q.contact_stiffness = p.value("contact_stiffness", q.contact_stiffness);
  q.damage_radius_m = p.value("damage_radius_m", q.damage_radius_m);
  q.active_region_margin_radii = p.value("active_region_margin_radii", q.active_region_margin_radii);
  if (m.tier == Tier::sph) return;
  f.zone_half_width_m = p.value("zone_half_width_m", 0.0);  // 0 = planned
  f.zone_depth_m = p.value("zone_depth_m", 0.0);
  f.growth_ratio = p.value("growth_ratio", preset ? preset->growth_ratio : f.growth_ratio);
  f.nested = p.value("mesh_grading", std::string("tensor")) == "nested";
  f.nested_layers = p.value("nested_layers", f.nested_layers);
  if (f.nested && p.contains("growth_ratio"))
    throw InputError("/model/params/growth_ratio", "is for mesh_grading \"tensor\": a nested mesh doubles its cubes "
                                                   "every nested_layers elements");
  if (!f.nested && f.nested_layers != FeParams{}.nested_layers)  // (the default given is as left out)
    throw InputError("/model/params/nested_layers", "needs mesh_grading \"nested\"");
  f.absorbing = p.value("absorbing", f.absorbing);
  f.hourglass_stiffness = p.value("hourglass_form", std::string("viscous")) == "stiffness";
  f.hourglass = p.value("hourglass", f.hourglass_stiffness ? 0.05 : 0.1);  // LS-DYNA's defaults of types 4 and 2
  f.bulk_q1 = p.value("bulk_q1", f.bulk_q1);
  f.bulk_q2 = p.value("bulk_q2", f.bulk_q2);
  f.mesh_cfl = p.value("mesh_cfl", f.mesh_cfl);
  f.subcycle_levels = p.value("subcycle_levels", f.subcycle_levels);
  const WaveClearance fallback = preset ? preset->clearance : f.clearance;
  f.clearance = p.value("wave_clearance", fallback == WaveClearance::run ? "run" : "contact") == "run"
                    ? WaveClearance::run
                    : WaveClearance::contact;
}

ModelSpec map_model(const json& mo) {
  ModelSpec out;
  tier_from_name(mo["tier"].get<std::string>(), out.tier);
  const json params = mo.value("params", json::object());
  if (out.tier == Tier::ode) out.ode = map_ode(params);
  if (is_discrete(out.tier)) map_discrete(params, out);
  return out;
}

// Grid values in milli-units, sorted; {from, to, step} includes `to` when
// it lies on the step (counted in integers, so 0.1 + 0.2 reaches 0.3).
std::vector<long long> map_axis(const json& axis) {
  auto milli = [](const json& x) { return std::llround(x.get<double>() * 1000.0); };
  std::vector<long long> out;
  if (axis.is_array()) {
    for (const auto& x : axis) out.push_back(milli(x));
  } else {
    const long long to = milli(axis["to"]), step = milli(axis["step"]);
    for (long long x = milli(axis["from"]); x <= to; x += step) out.push_back(x);
  }
  std::sort(out.begin(), out.end());
  return out;
}

// The expensive points: the grid's corners and the point nearest its centre
// (ties to the lower value), or the list as given, in milli-units.
MultiFidelity map_multi_fidelity(const json& m, const std::vector<long long>& angles,
                                 const std::vector<long long>& speeds) {
  MultiFidelity out;
  out.on = true;
  tier_from_name(m["cheap_tier"].get<std::string>(), out.cheap);
  const json& pts = m["expensive_points"];
  auto milli = [](const json& x) { return std::llround(x.get<double>() * 1000.0); };
  if (pts.is_string()) {
    auto nearest = [](const std::vector<long long>& axis) {
      const double mid = 0.5 * (axis.front() + axis.back());
      long long best = axis.front();
      for (long long x : axis)
        if (std::fabs(x - mid) < std::fabs(best - mid)) best = x;
      return best;
    };
    for (long long a : {angles.front(), angles.back()})
      for (long long v : {speeds.front(), speeds.back()}) out.points.emplace_back(a, v);
    out.points.emplace_back(nearest(angles), nearest(speeds));
  } else {
    for (const auto& p : pts) out.points.emplace_back(milli(p["angle_deg"]), milli(p["velocity_m_s"]));
  }
  std::sort(out.points.begin(), out.points.end());
  out.points.erase(std::unique(out.points.begin(), out.points.end()), out.points.end());
  return out;
}

OutputOptions map_output(const json& o) {
  OutputOptions out;
  for (const auto& name : o.value("compare_tiers", json::array())) {
    Tier t;
    tier_from_name(name.get<std::string>(), t);
    out.compare_tiers.push_back(t);
  }
  out.plots = o.value("plots", out.plots);
  out.snapshot_interval_s = o.value("snapshot_interval_s", out.snapshot_interval_s);
  return out;
}

}  // namespace

SweepSpec parse_sweep_spec(const json& j, const std::string& spec_dir) {
  check_against_schema(j, kSweepSpecSchema);
  check_grid_rules(j["grid"]);
  SweepSpec s;
  s.name = j["name"].get<std::string>();
  s.description = j.value("description", "");
  s.material = map_target(j["target"], spec_dir);
  s.erodent = map_erodent(j["erodent"]);
  s.impacts = map_impacts(j.value("impacts", json::object()));
  s.replicates = j.value("impacts", json::object()).value("replicates", 1);
  s.rate = map_rate(j.value("rate", json::object()));
  s.model = map_model(j["model"]);
  s.angles_milli_deg = map_axis(j["grid"]["angle_deg"]);
  s.velocities_milli_m_s = map_axis(j["grid"]["velocity_m_s"]);
  s.output = map_output(j.value("output", json::object()));
  if (j.contains("multi_fidelity"))
    s.multi_fidelity = map_multi_fidelity(j["multi_fidelity"], s.angles_milli_deg, s.velocities_milli_m_s);
  if (j.contains("checks")) s.checks = parse_checks(j["checks"]);
  check_spec_rules(s, j);

  json resolved = j;
  resolved["target"]["material"] = material_to_json(s.material);
  resolved["impacts"]["count"] = s.impacts.count;
  s.resolved = resolved;
  return s;
}

SweepSpec load_sweep_spec(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "cannot open spec file");
  json j;
  try {
    j = json::parse(in);
  } catch (const json::exception& e) {  // bad syntax, or a number beyond a double
    throw InputError("/", std::string("spec is not valid JSON: ") + e.what());
  }
  return parse_sweep_spec(j, fs::path(path).parent_path().string());
}

}  // namespace erosion
