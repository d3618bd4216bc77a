#include "sweeps/sweep_spec.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>

#include "io/json_reader.hpp"
#include "io/material_json.hpp"
#include "sweeps/resolution_presets.hpp"

namespace erosion {

using nlohmann::json;
namespace fs = std::filesystem;

namespace {

constexpr std::size_t kMaxGridPoints = 100000;

std::string find_material_file(const std::string& name, const std::string& spec_dir) {
  for (fs::path dir = fs::absolute(spec_dir.empty() ? "." : spec_dir).lexically_normal();;
       dir = dir.parent_path()) {
    for (const char* sub : {"materials", "cases/materials"}) {
      const fs::path p = dir / sub / (name + ".json");
      if (fs::exists(p)) return p.string();
    }
    if (dir == dir.root_path() || dir.empty()) break;
  }
  return "";
}

MaterialData parse_target(JsonObjectReader& root, const std::string& spec_dir) {
  auto target = root.object("target");
  const json& mat = target.raw("material");
  const std::string ptr = target.pointer("material");
  MaterialData m;
  if (mat.is_string()) {
    const std::string name = mat.get<std::string>();
    if (name.empty() || name.find('/') != std::string::npos || name.find("..") != std::string::npos)
      throw InputError(ptr, "must be a material name (no path separators)");
    const std::string file = find_material_file(name, spec_dir);
    if (file.empty())
      throw InputError(ptr, "unknown material \"" + name + "\" (no materials/" + name + ".json found)");
    try {
      m = load_material_file(file);
    } catch (const InputError& e) {
      throw InputError(ptr, "material file " + file + " is invalid: " + e.what());
    }
    if (m.name != name)
      throw InputError(ptr, "material file " + file + " names itself \"" + m.name + "\", not \"" + name + "\"");
  } else if (mat.is_object()) {
    m = material_from_json(mat, ptr);
  } else {
    throw InputError(ptr, std::string("must be a material name or an inline material object (got ") +
                              json_type_name(mat) + ")");
  }
  target.finish();
  return m;
}

ErodentSpec parse_erodent(JsonObjectReader& root) {
  auto e = root.object("erodent");
  ErodentSpec out;
  e.one_of("shape", {"sphere"});
  out.diameter_m = e.positive("diameter_m");
  out.density_kg_m3 = e.positive("density_kg_m3");
  out.rigid = e.boolean_or("rigid", true);
  if (!out.rigid) throw InputError(e.pointer("rigid"), "only rigid erodents are supported (must be true)");
  e.finish();
  return out;
}

ImpactSpec parse_impacts(JsonObjectReader& root) {
  ImpactSpec out;
  if (!root.has("impacts")) return out;
  auto im = root.object("impacts");
  const long long count = im.integer_or("count", 5);
  if (count < 2 || count > 1000)
    throw InputError(im.pointer("count"), "must be an integer in [2, 1000] (a slope needs two impacts)");
  out.count = static_cast<int>(count);
  const std::string pattern = im.one_of_or("pattern", {"same-point", "footprint"}, "same-point");
  if (pattern == "footprint") {
    out.pattern = ImpactPattern::footprint;
    out.footprint_radius_m = im.positive("footprint_radius_m");
    const long long seed = im.integer_or("seed", 1);
    if (seed < 0) throw InputError(im.pointer("seed"), "must be >= 0");
    out.seed = static_cast<std::uint64_t>(seed);
  }
  im.finish();
  return out;
}

ModelSpec parse_model(JsonObjectReader& root) {
  auto mo = root.object("model");
  ModelSpec out;
  const std::string tier = mo.one_of("tier", {"finnie", "bitter", "ode", "sph", "fe", "sph-fe"});
  tier_from_name(tier, out.tier);
  if (is_discrete(out.tier)) {
    auto p = mo.object("params");
    SphParams& q = out.sph;
    FeParams& f = out.fe;
    const bool meshed = out.tier != Tier::sph;
    const ResolutionPreset* preset = nullptr;
    if (p.has("resolution")) {
      std::vector<std::string> names;
      for (const auto& r : resolution_presets()) names.push_back(r.name);
      const std::string name = p.one_of("resolution", names);
      if (!meshed) throw InputError(p.pointer("resolution"), "is for the fe and sph-fe tiers (sph: give spacing_m)");
      preset = find_resolution_preset(name);
    }
    q.spacing_m = preset ? p.positive_or("spacing_m", preset->spacing_m) : p.positive("spacing_m");
    // fe and sph-fe: the scene builder plans the block and the zone sizes left out.
    q.block_half_width_m = meshed ? p.positive_or("block_half_width_m", 0.0) : p.positive("block_half_width_m");
    q.block_depth_m = meshed ? p.positive_or("block_depth_m", 0.0) : p.positive("block_depth_m");
    if (q.block_half_width_m > 0 && q.block_half_width_m < 4 * q.spacing_m)
      throw InputError(p.pointer("block_half_width_m"), "must be at least 4 x spacing_m");
    if (q.block_depth_m > 0 && q.block_depth_m < 6 * q.spacing_m)
      throw InputError(p.pointer("block_depth_m"), "must be at least 6 x spacing_m (two held layers below the impact)");
    if (!meshed) {
      const double count = 2.0 * q.block_half_width_m * 2.0 * q.block_half_width_m * q.block_depth_m /
                           (q.spacing_m * q.spacing_m * q.spacing_m);
      if (count > 5e7) throw InputError(p.pointer("spacing_m"), "gives more than 5e7 particles in the block");
    } else {
      f.zone_half_width_m = p.positive_or("zone_half_width_m", 0.0);
      f.zone_depth_m = p.positive_or("zone_depth_m", 0.0);
      if (f.zone_half_width_m > 0 && q.block_half_width_m > 0 && f.zone_half_width_m > q.block_half_width_m)
        throw InputError(p.pointer("zone_half_width_m"), "must not exceed block_half_width_m");
      if (f.zone_depth_m > 0 && q.block_depth_m > 0 && f.zone_depth_m > q.block_depth_m)
        throw InputError(p.pointer("zone_depth_m"), "must not exceed block_depth_m");
      if (f.zone_half_width_m > 0 && f.zone_half_width_m < 3 * q.spacing_m)
        throw InputError(p.pointer("zone_half_width_m"), "must be at least 3 x spacing_m");
      if (f.zone_depth_m > 0 && f.zone_depth_m < 3 * q.spacing_m)
        throw InputError(p.pointer("zone_depth_m"), "must be at least 3 x spacing_m");
      const double count = 2.0 * f.zone_half_width_m * 2.0 * f.zone_half_width_m * f.zone_depth_m /
                           (q.spacing_m * q.spacing_m * q.spacing_m);
      if (count > 5e7) throw InputError(p.pointer("spacing_m"), "gives more than 5e7 particles or elements in the zone");
      if (q.spacing_m < 0.5e-6) throw InputError(p.pointer("spacing_m"), "must be at least 0.5e-6 m");
      f.growth_ratio = p.in_range_or("growth_ratio", 1.0, 3.0, preset ? preset->growth_ratio : f.growth_ratio);
      f.absorbing = p.boolean_or("absorbing", f.absorbing);
      f.hourglass = p.in_range_or("hourglass", 0.0, 0.5, f.hourglass);
      f.bulk_q1 = p.in_range_or("bulk_q1", 0.0, 5.0, f.bulk_q1);
      f.bulk_q2 = p.in_range_or("bulk_q2", 0.0, 1.0, f.bulk_q2);
      f.mesh_cfl = p.in_range_or("mesh_cfl", 0.01, 1.0, f.mesh_cfl);
      const std::string fallback =
          preset && preset->clearance == WaveClearance::contact ? "contact" : "run";
      f.clearance = p.one_of_or("wave_clearance", {"run", "contact"}, fallback) == "run" ? WaveClearance::run
                                                                                       : WaveClearance::contact;
    }
    q.half_model = p.boolean_or("half_model", q.half_model);
    q.cfl = p.in_range_or("cfl", 0.01, 1.0, q.cfl);
    q.smoothing_ratio = p.in_range_or("smoothing_ratio", 1.0, 2.0, q.smoothing_ratio);
    q.artificial_stress = p.in_range_or("artificial_stress", 0.0, 1.0, q.artificial_stress);
    q.av_alpha = p.in_range_or("av_alpha", 0.0, 5.0, q.av_alpha);
    q.av_beta = p.in_range_or("av_beta", 0.0, 10.0, q.av_beta);
    q.end_time_factor = p.in_range_or("end_time_factor", 1.0, 10.0, q.end_time_factor);
    q.launch_gap_m = p.in_range_or("launch_gap_m", 0.0, 1e-2, q.launch_gap_m);  // 0: 0.1 spacing
    q.settle = p.boolean_or("settle", q.settle);
    q.settle_tolerance = p.in_range_or("settle_tolerance", 1e-6, 0.1, q.settle_tolerance);
    q.settle_rate_per_s = p.in_range_or("settle_rate_per_s", 0.0, 1e10, q.settle_rate_per_s);  // 0: c_s / R
    q.settle_to_equilibrium =
        p.one_of_or("settle_until", {"rest", "equilibrium"}, q.settle_to_equilibrium ? "equilibrium" : "rest") ==
        "equilibrium";
    q.heating = p.boolean_or("heating", q.heating);
    q.failure = p.boolean_or("failure", q.failure);
    q.friction_coefficient = p.in_range_or("friction_coefficient", 0.0, 2.0, q.friction_coefficient);
    if (p.has("damage_radius_m")) {
      if (out.tier == Tier::fe)
        throw InputError(p.pointer("damage_radius_m"),
                         "is for the sph and sph-fe tiers (the fe tier's damage is local)");
      q.damage_radius_m = p.in_range_or("damage_radius_m", 0.0, 1e-3, q.damage_radius_m);
      if (q.damage_radius_m > 0 && q.damage_radius_m < q.spacing_m)
        throw InputError(p.pointer("damage_radius_m"),
                         "must be 0 (local damage) or at least spacing_m (" + json(q.spacing_m).dump() +
                             "): a shorter radius averages over no neighbour");
    }
    p.finish();
  } else if (mo.has("params")) {
    auto p = mo.object("params");
    if (out.tier == Tier::ode) {
      OdeParams& o = out.ode;
      o.constraint_factor = p.in_range_or("constraint_factor", 1.0, 10.0, o.constraint_factor);
      o.tabor_strain_coeff = p.in_range_or("tabor_strain_coeff", 0.01, 1.0, o.tabor_strain_coeff);
      o.lip_fraction_alpha = p.in_range_or("lip_fraction_alpha", 0.0, 1.0, o.lip_fraction_alpha);
      o.failure_triaxiality = p.in_range_or("failure_triaxiality", -3.0, 3.0, o.failure_triaxiality);
      o.relative_tolerance = p.in_range_or("relative_tolerance", 1e-14, 1e-3, o.relative_tolerance);
    }
    p.finish();  // closed-form tiers take no parameters
  }
  mo.finish();
  return out;
}

std::vector<long long> parse_axis(JsonObjectReader& grid, const std::string& key, double lo,
                                  bool lo_open, double hi) {
  const json& v = grid.raw(key);
  const std::string ptr = grid.pointer(key);
  auto check = [&](double x, const std::string& where) {
    const bool low_ok = lo_open ? x > lo : x >= lo;
    if (!std::isfinite(x) || !low_ok || x > hi) {
      std::string rule = "must be in ";
      rule += (lo_open ? "(" : "[") + json(lo).dump() + ", " + json(hi).dump() + "] (got " + json(x).dump() + ")";
      throw InputError(where, rule);
    }
    const long long milli = std::llround(x * 1000.0);
    if (lo_open && milli <= std::llround(lo * 1000.0))
      throw InputError(where, "must be at least 0.001 above " + json(lo).dump() + " (grid resolution 0.001)");
    return milli;
  };
  std::vector<long long> out;
  if (v.is_array()) {
    if (v.empty()) throw InputError(ptr, "must not be empty");
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (!v[i].is_number())
        throw InputError(json_pointer_index(ptr, i),
                         std::string("must be a number (got ") + json_type_name(v[i]) + ")");
      out.push_back(check(v[i].get<double>(), json_pointer_index(ptr, i)));
    }
  } else if (v.is_object()) {
    JsonObjectReader r(v, ptr);
    const double from = r.number("from"), to = r.number("to"), step = r.number("step");
    check(from, r.pointer("from"));
    check(to, r.pointer("to"));
    if (!(step > 0)) throw InputError(r.pointer("step"), "must be > 0");
    if (step > 1e6) throw InputError(r.pointer("step"), "must be <= 1e6");
    if (to < from) throw InputError(r.pointer("to"), "must be >= from");
    r.finish();
    const long long f = std::llround(from * 1000), t = std::llround(to * 1000), s = std::llround(step * 1000);
    if (s <= 0) throw InputError(r.pointer("step"), "must be at least 0.0005 (grid resolution 0.001)");
    if ((t - f) / s + 1 > static_cast<long long>(kMaxGridPoints))
      throw InputError(ptr, "expands to more than 100000 points");
    for (long long x = f; x <= t; x += s) out.push_back(x);  // inclusive of `to` when on the step
  } else {
    throw InputError(ptr, std::string("must be a list of numbers or {from, to, step} (got ") +
                              json_type_name(v) + ")");
  }
  std::set<long long> seen;
  for (std::size_t i = 0; i < out.size(); ++i)
    if (!seen.insert(out[i]).second)
      throw InputError(v.is_array() ? json_pointer_index(ptr, i) : ptr, "duplicate grid value");
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

SweepSpec parse_sweep_spec(const json& j, const std::string& spec_dir) {
  JsonObjectReader root(j, "");
  SweepSpec s;
  s.name = root.string("name");
  if (s.name.empty()) throw InputError(root.pointer("name"), "must not be empty");
  for (char c : s.name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.'))
      throw InputError(root.pointer("name"), "may hold only letters, digits, '-', '_' and '.'");
  s.description = root.string_or("description", "");
  s.material = parse_target(root, spec_dir);
  s.erodent = parse_erodent(root);
  s.impacts = parse_impacts(root);
  s.model = parse_model(root);
  {
    auto grid = root.object("grid");
    s.angles_milli_deg = parse_axis(grid, "angle_deg", 0.0, true, 90.0);
    s.velocities_milli_m_s = parse_axis(grid, "velocity_m_s", 0.0, true, 10000.0);
    grid.finish();
    if (s.angles_milli_deg.size() * s.velocities_milli_m_s.size() > kMaxGridPoints)
      throw InputError(root.pointer("grid"), "has more than 100000 points");
  }
  if (root.has("output")) {
    auto out = root.object("output");
    if (out.has("compare_tiers")) {
      const json& ct = out.raw("compare_tiers");
      if (!ct.is_array()) throw InputError(out.pointer("compare_tiers"), "must be a list of tier names");
      for (std::size_t i = 0; i < ct.size(); ++i) {
        Tier t;
        if (!ct[i].is_string() || !tier_from_name(ct[i].get<std::string>(), t) || t == Tier::ode)
          throw InputError(json_pointer_index(out.pointer("compare_tiers"), i),
                           "must be one of \"finnie\", \"bitter\"");
        if ((t == Tier::finnie && !s.material.has_finnie) || (t == Tier::bitter && !s.material.has_bitter))
          throw InputError(json_pointer_index(out.pointer("compare_tiers"), i),
                           "the material has no erosion_constants for this model");
        if (std::find(s.output.compare_tiers.begin(), s.output.compare_tiers.end(), t) != s.output.compare_tiers.end())
          throw InputError(json_pointer_index(out.pointer("compare_tiers"), i), "duplicate tier");
        s.output.compare_tiers.push_back(t);
      }
    }
    s.output.plots = out.boolean_or("plots", true);
    if (out.has("snapshot_interval_s")) {
      s.output.snapshot_interval_s = out.positive("snapshot_interval_s");
      if (!is_discrete(s.model.tier))
        throw InputError(out.pointer("snapshot_interval_s"), "is for the sph, fe and sph-fe tiers");
    }
    out.finish();
  }
  if (root.has("checks")) s.checks = parse_checks(root.raw("checks"), root.pointer("checks"));
  root.finish();
  if ((s.model.tier == Tier::finnie && !s.material.has_finnie) ||
      (s.model.tier == Tier::bitter && !s.material.has_bitter))
    throw InputError("/model/tier", "the material has no erosion_constants for this tier");

  json resolved = j;
  resolved["target"]["material"] = material_to_json(s.material);
  resolved["impacts"]["count"] = s.impacts.count;
  s.resolved = resolved;
  return s;
}

MaterialData resolve_material(const std::string& name_or_path, const std::string& start_dir) {
  if (fs::path(name_or_path).extension() == ".json" && fs::exists(name_or_path))
    return load_material_file(name_or_path);
  const std::string file = find_material_file(name_or_path, start_dir);
  if (file.empty()) throw InputError(name_or_path, "unknown material (no materials/" + name_or_path + ".json found)");
  return load_material_file(file);
}

SweepSpec load_sweep_spec(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "cannot open spec file");
  json j;
  try {
    j = json::parse(in);
  } catch (const json::parse_error& e) {
    throw InputError("/", std::string("spec is not valid JSON: ") + e.what());
  }
  return parse_sweep_spec(j, fs::path(path).parent_path().string());
}

}  // namespace erosion
