#include "scene/target_model.hpp"

#include <stdexcept>

#include "fe/hex_mesh.hpp"
#include "fe/nested_mesh.hpp"
#include "sph/lattice.hpp"

namespace erosion {

namespace {

// The mesh of the fe and sph-fe tiers (zone sizes are whole spacings, so
// that particles fill the hole exactly).
fe::HexMesh target_mesh(const CaseSpec& spec, const ScenePlan& plan, bool half) {
  const SphParams& sp = spec.model.sph;
  const FeParams& fp = spec.model.fe;
  if (fp.nested) {  // the plan's sizes are already the nested mesher's (scene_plan.cpp)
    fe::NestedBlockSpec n = nested_block_spec(spec, plan);
    n.half_model = half;
    return fe::build_nested_block(n);
  }
  fe::GradedBlockSpec g;
  g.half_width = plan.block_half_width_m;
  g.depth = plan.block_depth_m;
  g.half_model = half;
  g.fine_size = sp.spacing_m;
  g.fine_half_width = plan.zone_half_width_x_m;
  g.fine_half_width_y = plan.zone_half_width_y_m;
  g.fine_depth = plan.zone_depth_m;
  g.growth = fp.growth_ratio;
  g.hole = spec.model.tier == Tier::sph_fe;
  g.absorbing_bottom = g.absorbing_sides = fp.absorbing;
  return fe::build_graded_block(g);
}

}  // namespace

MaterialModel case_material_model(const CaseSpec& spec) {
  MaterialModel model = MaterialModel::from(spec.material);
  const SphParams& sp = spec.model.sph;
  model.heating = sp.heating;
  model.failure = sp.failure;
  model.crack_band = sp.failure_model == FailureModel::crack_band;
  model.softening = sp.softening;
  model.fracture_energy = sp.fracture_energy_scale * spec.material.fracture_energy_j_m2();
  return model;
}

TargetModel build_target_model(const CaseSpec& spec, const ScenePlan& plan, bool half) {
  const SphParams& sp = spec.model.sph;
  const Tier tier = spec.model.tier;
  TargetModel t;
  t.material = case_material_model(spec);
  t.half_model = half;
  t.spacing = sp.spacing_m;
  const double s = sp.spacing_m;
  if (tier == Tier::sph || tier == Tier::sph_fe) {
    sph::SphOptions opt;
    opt.spacing = s;
    opt.smoothing_ratio = sp.smoothing_ratio;
    opt.cfl = sp.cfl;
    opt.artificial_stress = sp.artificial_stress;
    opt.av_alpha = sp.av_alpha;
    opt.av_beta = sp.av_beta;
    opt.symmetry_y = half;
    opt.damage_radius = sp.damage_radius_m;
    t.particles = std::make_unique<sph::SphBody>(t.material, opt);
  }
  if (tier == Tier::sph) {
    const double w = sp.block_half_width_m, d = sp.block_depth_m;
    sph::fill_box(t.particles->particles(), t.material, s, {-w, w, half ? 0.0 : -w, w, -d, 0.0}, -d + 2.0 * s);
  } else {
    const FeParams& fp = spec.model.fe;
    fe::FeOptions fo;
    fo.hourglass = fp.hourglass;
    fo.hourglass_form = fp.hourglass_stiffness ? fe::HourglassForm::stiffness : fe::HourglassForm::viscous;
    fo.cfl = fp.mesh_cfl;
    fo.subcycle_levels = fp.subcycle_levels;
    fo.bulk_q1 = fp.bulk_q1;
    fo.bulk_q2 = fp.bulk_q2;
    t.mesh = std::make_unique<fe::FeBody>(t.material, fo, target_mesh(spec, plan, half));
    fe::FeBody& mesh = *t.mesh;
    if (!fp.absorbing)  // without dampers the bottom is held
      for (std::size_t a = 0; a < mesh.nodes(); ++a)
        if (mesh.z[a] <= -plan.block_depth_m * (1 - 1e-12)) mesh.fixed[a] = fe::kNodeFixX | fe::kNodeFixY | fe::kNodeFixZ;
    if (tier == Tier::sph_fe) {
      const double wx = plan.zone_half_width_x_m, wy = plan.zone_half_width_y_m, d = plan.zone_depth_m;
      sph::fill_box(t.particles->particles(), t.material, s, {-wx, wx, half ? 0.0 : -wy, wy, -d, 0.0});
      t.tie = std::make_unique<coupling::Tie>(mesh);
      t.tie->tie(t.particles->particles(), 0.75 * s);
    }
  }
  LoopOptions lo;
  lo.half_model = half;
  lo.contact.friction = sp.friction_coefficient;
  lo.contact.particle_stiffness = sp.contact_stiffness;
  t.loop = std::make_unique<ExplicitLoop>(t.material, LoopBodies{t.particles.get(), t.mesh.get(), t.tie.get()}, lo);
  return t;
}

}  // namespace erosion
