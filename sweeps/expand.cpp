#include "sweeps/expand.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdio>

#include "sweeps/material_json.hpp"

namespace erosion {

using nlohmann::json;

std::string hash_hex(const std::string& text) {
  std::uint64_t h = 1469598103934665603ULL;  // FNV-1a offset basis
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ULL;
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

std::string milli_label(long long milli, int int_digits) {
  const long long whole = milli / 1000, frac = milli % 1000;
  char buf[64];
  std::snprintf(buf, sizeof buf, "%0*lld", int_digits, whole);
  std::string out = buf;
  if (frac != 0) {
    std::snprintf(buf, sizeof buf, "%03lld", frac);
    std::string f = buf;
    while (!f.empty() && f.back() == '0') f.pop_back();
    out += "p" + f;
  }
  return out;
}

json canonical_case(const SweepSpec& s, long long angle_milli, long long velocity_milli, int replicate) {
  json model = {{"tier", tier_name(s.model.tier)}};
  if (s.model.tier == Tier::ode)
    model["params"] = {{"constraint_factor", s.model.ode.constraint_factor},
                       {"tabor_strain_coeff", s.model.ode.tabor_strain_coeff},
                       {"lip_fraction_alpha", s.model.ode.lip_fraction_alpha},
                       {"failure_triaxiality", s.model.ode.failure_triaxiality},
                       {"relative_tolerance", s.model.ode.relative_tolerance}};
  if (is_discrete(s.model.tier)) {
    const SphParams& q = s.model.sph;
    model["params"] = {{"spacing_m", q.spacing_m}, {"block_half_width_m", q.block_half_width_m},
                       {"block_depth_m", q.block_depth_m}, {"half_model", q.half_model}, {"cfl", q.cfl},
                       {"smoothing_ratio", q.smoothing_ratio}, {"artificial_stress", q.artificial_stress},
                       {"av_alpha", q.av_alpha}, {"av_beta", q.av_beta}, {"end_time_factor", q.end_time_factor},
                       {"heating", q.heating}, {"failure", q.failure}, {"settle", q.settle}};
    if (q.friction_coefficient > 0)  // only when set, so that frictionless cases keep their ids
      model["params"]["friction_coefficient"] = q.friction_coefficient;
    if (q.launch_gap_m > 0) model["params"]["launch_gap_m"] = q.launch_gap_m;  // likewise
    if (q.contact_stiffness != SphParams{}.contact_stiffness)  // likewise
      model["params"]["contact_stiffness"] = q.contact_stiffness;
    if (q.damage_radius_m > 0) model["params"]["damage_radius_m"] = q.damage_radius_m;  // likewise
    if (q.active_region_margin_radii >= 0)  // likewise
      model["params"]["active_region_margin_radii"] = q.active_region_margin_radii;
    if (q.failure_model == FailureModel::crack_band) {  // likewise: jc cases keep their ids
      model["params"]["failure_model"] = "crack-band";
      model["params"]["softening"] = q.softening == Softening::linear ? "linear" : "exponential";
      model["params"]["fracture_energy_scale"] = q.fracture_energy_scale;
    }
    if (q.settle && q.settle_tolerance != SphParams{}.settle_tolerance)
      model["params"]["settle_tolerance"] = q.settle_tolerance;
    if (q.settle && q.settle_rate_per_s != SphParams{}.settle_rate_per_s)
      model["params"]["settle_rate_per_s"] = q.settle_rate_per_s;
    if (q.settle && q.settle_to_equilibrium != SphParams{}.settle_to_equilibrium)
      model["params"]["settle_until"] = q.settle_to_equilibrium ? "equilibrium" : "rest";
    if (s.model.tier != Tier::sph) {
      const FeParams& f = s.model.fe;
      model["params"].update({{"zone_half_width_m", f.zone_half_width_m}, {"zone_depth_m", f.zone_depth_m},
                              {"growth_ratio", f.growth_ratio}, {"absorbing", f.absorbing},
                              {"hourglass", f.hourglass}, {"bulk_q1", f.bulk_q1}, {"bulk_q2", f.bulk_q2}});
      if (f.mesh_cfl != FeParams{}.mesh_cfl) model["params"]["mesh_cfl"] = f.mesh_cfl;  // likewise
      if (f.hourglass_stiffness) model["params"]["hourglass_form"] = "stiffness";  // likewise
      if (f.subcycle_levels > 0) model["params"]["subcycle_levels"] = f.subcycle_levels;  // likewise
      if (f.nested) {  // likewise; the growth ratio is not read then
        model["params"]["mesh_grading"] = "nested";
        model["params"]["mesh_rules"] = "nested-mesh/1";  // how the mesher sizes the zone, shells and block
        model["params"]["nested_layers"] = f.nested_layers;
        model["params"].erase("growth_ratio");
      }
      // Planned sizes: the rule that plans them is part of the case.
      if (q.block_half_width_m == 0 || q.block_depth_m == 0)
        model["params"]["wave_clearance"] = f.clearance == WaveClearance::run ? "run" : "contact";
      if (q.block_half_width_m == 0 || q.block_depth_m == 0 || f.zone_half_width_m == 0 || f.zone_depth_m == 0)
        model["params"]["scene_rules"] = "scene-plan/4";
    }
  }
  const char* pattern = s.impacts.pattern == ImpactPattern::same_point  ? "same-point"
                        : s.impacts.pattern == ImpactPattern::footprint ? "footprint"
                                                                        : "patch";
  json impacts = {{"count", s.impacts.count}, {"pattern", pattern}};
  if (s.impacts.pattern == ImpactPattern::footprint) impacts["footprint_radius_m"] = s.impacts.footprint_radius_m;
  if (s.impacts.pattern == ImpactPattern::patch) {
    impacts["patch_side_m"] = s.impacts.patch_side_m;  // 0: planned
    impacts["patch_rules"] = "3 ODE crater diameters/1";
  }
  if (s.impacts.random()) impacts["seed"] = replicate_seed(s.impacts.seed, replicate);
  json material = material_to_json(s.material);
  for (const char* k : {"name", "description", "source"}) material.erase(k);  // words do not change results
  if (material.contains("erosion_constants"))
    for (auto& [model, block] : material["erosion_constants"].items()) block.erase("source");
  // The fracture toughness enters only the crack-band model: jc cases keep their ids.
  material.erase("hardness");  // read by the CFD export only, by no tier
  if (s.model.sph.failure_model != FailureModel::crack_band || !is_discrete(s.model.tier)) material.erase("fracture");
  else material["fracture"].erase("source");
  return {{"angle_milli_deg", angle_milli},
          {"velocity_milli_m_s", velocity_milli},
          {"material", material},
          {"erodent",
           {{"diameter_m", s.erodent.diameter_m}, {"density_kg_m3", s.erodent.density_kg_m3}, {"rigid", s.erodent.rigid}}},
          {"impacts", impacts},
          {"model", model}};
}

std::vector<SweepCase> expand_sweep(const SweepSpec& s) {
  std::vector<SweepCase> out;
  auto expensive = [&](long long a, long long v) {
    const auto& p = s.multi_fidelity.points;
    return !s.multi_fidelity.on || std::find(p.begin(), p.end(), std::make_pair(a, v)) != p.end();
  };
  for (long long a : s.angles_milli_deg)
    for (long long v : s.velocities_milli_m_s)
      for (int r = 1; r <= s.replicates && expensive(a, v); ++r) {
        SweepCase c;
        c.angle_milli_deg = a;
        c.velocity_milli_m_s = v;
        c.replicate = r;
        c.canonical = canonical_case(s, a, v, r);
        c.param_hash = hash_hex(c.canonical.dump());  // keys sorted: canonical text
        const std::string rep = s.replicates > 1 ? "_r" + std::to_string(r) : "";
        c.spec.id = "a" + milli_label(a, 1) + "_v" + milli_label(v, 3) + rep + "-" + c.param_hash.substr(0, 8);
        // The same history with another impact count: the first impacts are the same.
        nlohmann::json history = c.canonical;
        history["impacts"].erase("count");
        c.spec.history_key = "a" + milli_label(a, 1) + "_v" + milli_label(v, 3) + rep + "-" + hash_hex(history.dump());
        c.spec.angle_deg = a / 1000.0;
        c.spec.velocity_m_s = v / 1000.0;
        c.spec.material = s.material;
        c.spec.erodent = s.erodent;
        c.spec.impacts = s.impacts;
        c.spec.impacts.seed = replicate_seed(s.impacts.seed, r);
        c.spec.model = s.model;
        out.push_back(std::move(c));
      }
  return out;
}

}  // namespace erosion
