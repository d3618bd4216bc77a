#include "sweeps/spec_rules.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "core/input_error.hpp"

namespace erosion {

using nlohmann::json;

namespace {

constexpr long long kMaxGridPoints = 100000;
constexpr double kMaxCells = 5e7;  // particles or elements in one block or zone

std::string text(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", x);
  return buf;
}

// Grid values are kept in milli-units (milli-degrees, mm/s), so that case
// ids and hashes are exact; a value must stay above 0 once rounded.
long long milli(double x, const std::string& pointer) {
  const long long m = std::llround(x * 1000.0);
  if (m <= 0) throw InputError(pointer, "rounds to 0 at the grid resolution 0.001 (got " + text(x) + ")");
  return m;
}

void check_axis(const json& axis, const std::string& pointer) {
  if (axis.is_array()) {
    std::map<long long, std::size_t> seen;
    for (std::size_t i = 0; i < axis.size(); ++i) {
      const std::string at = pointer + "/" + std::to_string(i);
      const auto [it, fresh] = seen.emplace(milli(axis[i].get<double>(), at), i);
      if (!fresh)
        throw InputError(at, "duplicate grid value: equals item " + std::to_string(it->second) +
                                 " at the grid resolution 0.001");
    }
    return;
  }
  const long long from = milli(axis["from"].get<double>(), pointer + "/from");
  const long long to = milli(axis["to"].get<double>(), pointer + "/to");
  const long long step = std::llround(axis["step"].get<double>() * 1000.0);  // >= 1: the schema's minimum
  if (to < from) throw InputError(pointer + "/to", "must be >= from");
  if ((to - from) / step + 1 > kMaxGridPoints)
    throw InputError(pointer, "expands to more than " + std::to_string(kMaxGridPoints) + " points");
}

// Cells of size spacing^3 in a box [-w, w] x [-w, w] x [-d, 0].
double cells(double half_width, double depth, double spacing) {
  return 2.0 * half_width * 2.0 * half_width * depth / (spacing * spacing * spacing);
}

void check_discrete_params(const ModelSpec& m, const json& given) {
  const std::string at = "/model/params/";
  const SphParams& q = m.sph;
  const FeParams& f = m.fe;
  const bool meshed = m.tier != Tier::sph;
  // Sizes of 0 are planned by the scene builder (fe, sph-fe only).
  if (q.block_half_width_m > 0 && q.block_half_width_m < 4 * q.spacing_m)
    throw InputError(at + "block_half_width_m", "must be at least 4 x spacing_m (" + text(4 * q.spacing_m) + ")");
  if (q.block_depth_m > 0 && q.block_depth_m < 6 * q.spacing_m)
    throw InputError(at + "block_depth_m", "must be at least 6 x spacing_m (" + text(6 * q.spacing_m) +
                                               "): two held layers below the impact");
  if (!meshed) {
    if (cells(q.block_half_width_m, q.block_depth_m, q.spacing_m) > kMaxCells)
      throw InputError(at + "spacing_m", "gives more than 5e7 particles in the block");
  } else {
    if (f.zone_half_width_m > 0 && q.block_half_width_m > 0 && f.zone_half_width_m > q.block_half_width_m)
      throw InputError(at + "zone_half_width_m", "must not exceed block_half_width_m");
    if (f.zone_depth_m > 0 && q.block_depth_m > 0 && f.zone_depth_m > q.block_depth_m)
      throw InputError(at + "zone_depth_m", "must not exceed block_depth_m");
    if (f.zone_half_width_m > 0 && f.zone_half_width_m < 3 * q.spacing_m)
      throw InputError(at + "zone_half_width_m", "must be at least 3 x spacing_m (" + text(3 * q.spacing_m) + ")");
    if (f.zone_depth_m > 0 && f.zone_depth_m < 3 * q.spacing_m)
      throw InputError(at + "zone_depth_m", "must be at least 3 x spacing_m (" + text(3 * q.spacing_m) + ")");
    if (cells(f.zone_half_width_m, f.zone_depth_m, q.spacing_m) > kMaxCells)
      throw InputError(at + "spacing_m", "gives more than 5e7 particles or elements in the zone");
  }
  if (given.contains("damage_radius_m")) {
    if (m.tier == Tier::fe)
      throw InputError(at + "damage_radius_m", "is for the sph and sph-fe tiers (the fe tier's damage is local)");
    if (q.damage_radius_m > 0 && q.damage_radius_m < q.spacing_m)
      throw InputError(at + "damage_radius_m", "must be 0 (local damage) or at least spacing_m (" + text(q.spacing_m) +
                                                   "): a shorter radius averages over no neighbour");
  }
}

bool has_constants(const MaterialData& m, Tier t) {
  return (t != Tier::finnie || m.has_finnie) && (t != Tier::bitter || m.has_bitter);
}

}  // namespace

void check_grid_rules(const json& grid) {
  check_axis(grid["angle_deg"], "/grid/angle_deg");
  check_axis(grid["velocity_m_s"], "/grid/velocity_m_s");
}

// The crack-band model needs the material's fracture toughness and local damage.
void check_failure_model(const SweepSpec& s) {
  const std::string at = "/model/params/";
  const SphParams& q = s.model.sph;
  const bool band = q.failure_model == FailureModel::crack_band;
  if (!band) {  // their defaults change nothing; another value would be silently ignored
    if (q.softening != Softening::linear) throw InputError(at + "softening", "is for failure_model \"crack-band\"");
    if (q.fracture_energy_scale != 1.0)
      throw InputError(at + "fracture_energy_scale", "is for failure_model \"crack-band\"");
    return;
  }
  if (!s.material.has_fracture)
    throw InputError(at + "failure_model",
                     "\"crack-band\" needs the material's fracture block (K_IC_pa_sqrt_m and its source): "
                     "the material \"" + s.material.name + "\" has none");
  if (q.damage_radius_m > 0)
    throw InputError(at + "damage_radius_m", "must be 0 with failure_model \"crack-band\" (its length is the "
                                             "particle's own: non-local averaging is for jc)");
}

// A patch on the sph tier's given block must leave the block's edge clear;
// a steady-state measure needs impacts for an incubation and two thirds.
void check_impact_rules(const SweepSpec& s) {
  const ImpactSpec& im = s.impacts;
  if (s.rate.steady_state && im.count < 6)
    throw InputError("/rate/steady_state", "needs impacts/count >= 6 (got " + std::to_string(im.count) +
                                               "): an incubation and the middle and last thirds of the steady part");
  const SphParams& q = s.model.sph;
  if (q.active_region_margin_radii >= 0) {
    const std::string at = "/model/params/active_region_margin_radii";
    if (!im.random())
      throw InputError(at, "is for random aim points (impacts/pattern \"patch\" or \"footprint\"): same-point "
                           "impacts have one region, the planned block");
    if (q.damage_radius_m > 0)
      throw InputError(at, "needs local damage (damage_radius_m 0): a held particle would take averaged damage");
    if (s.output.snapshot_interval_s > 0)
      throw InputError(at, "is not combined with output/snapshot_interval_s yet");
  }
  if (im.pattern != ImpactPattern::patch || s.model.tier != Tier::sph) return;
  if (!(im.patch_side_m > 0))
    throw InputError("/impacts/patch_side_m", "is required on the sph tier (its block is given, not planned)");
  if (0.5 * im.patch_side_m + 4 * q.spacing_m > q.block_half_width_m)
    throw InputError("/impacts/patch_side_m", "must leave 4 spacings to the block's edge: at most " +
                                                  text(2 * (q.block_half_width_m - 4 * q.spacing_m)) + " here");
}

// The expensive points lie on the grid and determine the correction; the
// expensive tier is not the cheap one's kind.
void check_multi_fidelity(const SweepSpec& s) {
  const MultiFidelity& m = s.multi_fidelity;
  if (!m.on) return;
  const std::string at = "/multi_fidelity/";
  if (!is_discrete(s.model.tier))
    throw InputError(at + "cheap_tier", "the model's tier is the expensive one and must be sph, fe or sph-fe");
  if (!has_constants(s.material, m.cheap))
    throw InputError(at + "cheap_tier", std::string("the material has no erosion_constants.") + tier_name(m.cheap));
  auto on = [](const std::vector<long long>& axis, long long x) {
    return std::find(axis.begin(), axis.end(), x) != axis.end();
  };
  for (std::size_t i = 0; i < m.points.size(); ++i)
    if (!on(s.angles_milli_deg, m.points[i].first) || !on(s.velocities_milli_m_s, m.points[i].second))
      throw InputError(at + "expensive_points", "a point at " + text(m.points[i].first / 1000.0) + " deg, " +
                                                    text(m.points[i].second / 1000.0) + " m/s is not on the grid");
  if (m.points.size() < 4)
    throw InputError(at + "expensive_points", "needs at least 4 distinct grid points (3 coefficients and one "
                                              "degree of freedom); has " + std::to_string(m.points.size()));
  if (s.replicates > 1) throw InputError(at + "expensive_points", "is not combined with impacts/replicates yet");
}

void check_spec_rules(const SweepSpec& s, const json& j) {
  check_multi_fidelity(s);
  if (is_discrete(s.model.tier)) {
    check_discrete_params(s.model, j["model"]["params"]);
    check_failure_model(s);
  }
  check_impact_rules(s);
  if (static_cast<double>(s.angles_milli_deg.size()) * static_cast<double>(s.velocities_milli_m_s.size()) *
          s.replicates >
      kMaxGridPoints)
    throw InputError("/grid", "has more than " + std::to_string(kMaxGridPoints) + " points (grid points x replicates)");
  for (std::size_t i = 0; i < s.output.compare_tiers.size(); ++i)
    if (!has_constants(s.material, s.output.compare_tiers[i]))
      throw InputError("/output/compare_tiers/" + std::to_string(i),
                       std::string("the material has no erosion_constants.") + tier_name(s.output.compare_tiers[i]));
  if (s.output.snapshot_interval_s > 0 && !is_discrete(s.model.tier))
    throw InputError("/output/snapshot_interval_s", "is for the sph, fe and sph-fe tiers");
  if (!has_constants(s.material, s.model.tier))
    throw InputError("/model/tier", std::string("the material has no erosion_constants.") + tier_name(s.model.tier) +
                                        " for this tier");
}

}  // namespace erosion
