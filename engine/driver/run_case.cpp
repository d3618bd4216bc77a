// run_case: the tiers behind the api, one case in, one result out.
#include "api/run_case.hpp"

#include <chrono>
#include <cmath>

#include "models/bitter.hpp"
#include "models/finnie.hpp"
#include "models/ode_impact.hpp"
#include "scene/impact_pattern.hpp"
#include "materials/material_path.hpp"
#include "scene/impact_run.hpp"
#include "scene/scene_plan.hpp"

namespace erosion {

namespace {

// One impact of a memoryless tier (closed forms, ODE): every impact of a case
// gives the same crater, so the case repeats it at each aim point.
bool single_impact(const CaseSpec& spec, ImpactResult& im, long long& steps, std::string& why) {
  const double m = spec.erodent.mass_kg();
  const MaterialData& mat = spec.material;
  switch (spec.model.tier) {
    case Tier::finnie: {
      if (!mat.has_finnie) { why = "material has no erosion_constants/finnie"; return false; }
      im.mass_loss_kg = mat.density_kg_m3 * finnie_volume_per_impact_m3(mat.finnie, m, spec.velocity_m_s,
                                                                         spec.angle_deg);
      return true;
    }
    case Tier::bitter: {
      if (!mat.has_bitter) { why = "material has no erosion_constants/bitter"; return false; }
      ErodentElastic rigid;
      rigid.youngs_modulus_pa = spec.erodent.rigid ? INFINITY : 210e9;
      const BitterTerms b = bitter_volume_per_impact(mat.bitter, mat.elastic, rigid, m,
                                                     spec.erodent.density_kg_m3, spec.velocity_m_s,
                                                     spec.angle_deg);
      im.mass_loss_kg = mat.density_kg_m3 * b.total_m3();
      return true;
    }
    case Tier::sph:
    case Tier::fe:
    case Tier::sph_fe:
      break;  // not memoryless: run_case handles them
    case Tier::ode: {
      const OdeImpactOutcome o = simulate_ode_impact(mat, spec.erodent, spec.model.ode,
                                                     spec.velocity_m_s, spec.angle_deg);
      steps += o.steps;
      if (!o.ok) { why = o.diagnostics; return false; }
      im = o.impact;
      im.mass_loss_kg = hutchings_removed_mass_kg(mat, spec.erodent, spec.model.ode, spec.velocity_m_s,
                                                  o.impact.displaced_volume_m3, o.max_contact_radius_m);
      return true;
    }
  }
  why = "unknown tier";
  return false;
}

}  // namespace

CaseResult run_case(const CaseSpec& spec, Observer& observer) {
  if (is_discrete(spec.model.tier)) return run_discrete_impacts(spec, observer);
  const auto start = std::chrono::steady_clock::now();
  CaseResult r;
  r.impacting_mass_per_impact_kg = spec.erodent.mass_kg();
  ImpactResult one;
  std::string why;
  if (!single_impact(spec, one, r.steps, why)) {
    r.status = CaseStatus::failed;
    r.diagnostics = why;
  } else {
    double cumulative = 0;
    // The tier has no memory: the aim points are only recorded (a planned
    // patch is sized as the discretised tiers size it).
    const bool planned_patch = spec.impacts.pattern == ImpactPattern::patch && !(spec.impacts.patch_side_m > 0);
    const double side = planned_patch ? plan_scene(spec).patch_side_m : 0.0;
    for (const auto& [ox, oy] : impact_offsets(spec.impacts, side)) {
      if (observer.cancelled()) {
        r.status = CaseStatus::failed;
        r.diagnostics = "cancelled";
        break;
      }
      ImpactResult im = one;
      im.offset_x_m = ox;
      im.offset_y_m = oy;
      cumulative += im.mass_loss_kg;
      r.impacts.push_back(im);
      r.cumulative_mass_loss_kg.push_back(cumulative);
    }
    r.crater_depth_m = one.crater_depth_m;
  }
  r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

std::string plan_summary(const CaseSpec& spec) { return plan_scene(spec).summary; }

double expected_cost(const CaseSpec& spec) {
  if (!is_discrete(spec.model.tier)) return 1.0;
  try {
    const ScenePlan p = plan_scene(spec);
    const double s = spec.model.sph.spacing_m;
    if (!(s > 0) || !(p.wave_speed_m_s > 0)) return 0.0;
    const double points = 2.0 * p.zone_half_width_x_m * p.zone_half_width_y_m * p.zone_depth_m / (s * s * s);
    const double steps = p.end_time_s * p.wave_speed_m_s / s;
    return points * steps;
  } catch (const std::exception&) {
    return 0.0;
  }
}

std::vector<PathSample> drive_material_point(const MaterialData& material, const MaterialSwitches& switches,
                                             const PathOptions& options) {
  MaterialModel model = MaterialModel::from(material);
  model.heating = switches.heating;
  model.failure = switches.failure;
  model.crack_band = switches.failure_model == FailureModel::crack_band;
  model.softening = switches.softening;
  model.fracture_energy = switches.fracture_energy_scale * material.fracture_energy_j_m2();
  return run_material_path(model, options);
}

}  // namespace erosion
