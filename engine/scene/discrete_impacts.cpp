#include "scene/discrete_impacts.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include <memory>

#include "api/impact_pattern.hpp"
#include "coupling/tied_fe_body.hpp"
#include "fe/fe_body.hpp"
#include "sph/lattice.hpp"
#include "sph/sph_solver.hpp"

namespace erosion {

namespace {

using sph::RigidSphere;
using sph::SphSolver;

// Largest downward displacement of an intact particle of the original
// surface layer, or of a live node of the original top face.
double crater_depth(const sph::Particles& p, const fe::FeBody* body) {
  double deepest = 0;
  for (std::size_t i = 0; i < p.n_real; ++i)
    if (p.top[i] && !p.mat.failed[i]) deepest = std::max(deepest, p.z0[i] - p.z[i]);
  if (body)
    for (std::size_t a = 0; a < body->nodes(); ++a)
      if (body->mesh().z[a] == 0.0 && body->live_elements[a] > 0) deepest = std::max(deepest, -body->z[a]);
  return deepest;
}

// The mesh of the fe and sph-fe tiers.
// Zone sizes are rounded to whole spacings, so that particles fill the hole exactly.
double whole_spacings(double length, double s) { return std::max(3.0, std::round(length / s)) * s; }

fe::HexMesh target_mesh(const CaseSpec& spec, bool half) {
  const SphParams& sp = spec.model.sph;
  const FeParams& fp = spec.model.fe;
  fe::GradedBlockSpec g;
  g.half_width = sp.block_half_width_m;
  g.depth = sp.block_depth_m;
  g.half_model = half;
  g.fine_size = sp.spacing_m;
  g.fine_half_width = whole_spacings(fp.zone_half_width_m, sp.spacing_m);
  g.fine_depth = whole_spacings(fp.zone_depth_m, sp.spacing_m);
  g.growth = fp.growth_ratio;
  g.hole = spec.model.tier == Tier::sph_fe;
  g.absorbing_bottom = g.absorbing_sides = fp.absorbing;
  return fe::build_graded_block(g);
}

}  // namespace

CaseResult run_discrete_impacts(const CaseSpec& spec, Observer& observer) {
  const auto start = std::chrono::steady_clock::now();
  CaseResult r;
  r.impacting_mass_per_impact_kg = spec.erodent.mass_kg();
  const SphParams& sp = spec.model.sph;

  MaterialModel model = MaterialModel::from(spec.material);
  model.heating = sp.heating;
  model.failure = sp.failure;

  const auto offsets = impact_offsets(spec.impacts);
  bool half = sp.half_model;
  for (const auto& o : offsets)
    if (o.second != 0.0) half = false;
  if (sp.half_model && !half) r.diagnostics += "aim points off the symmetry plane: full model used; ";

  sph::SphOptions opt;
  opt.spacing = sp.spacing_m;
  opt.smoothing_ratio = sp.smoothing_ratio;
  opt.cfl = sp.cfl;
  opt.artificial_stress = sp.artificial_stress;
  opt.av_alpha = sp.av_alpha;
  opt.av_beta = sp.av_beta;
  opt.symmetry_y = half;
  opt.friction = sp.friction_coefficient;
  SphSolver solver(model, opt);
  const double s = sp.spacing_m;
  const Tier tier = spec.model.tier;
  std::unique_ptr<fe::FeBody> mesh_body;
  std::unique_ptr<coupling::TiedFeBody> tie;
  if (tier == Tier::sph) {
    const double w = sp.block_half_width_m, d = sp.block_depth_m;
    sph::fill_box(solver.particles(), model, s, {-w, w, half ? 0.0 : -w, w, -d, 0.0}, -d + 2.0 * s);
  } else {
    const FeParams& fp = spec.model.fe;
    fe::FeOptions fo;
    fo.hourglass = fp.hourglass;
    fo.bulk_q1 = fp.bulk_q1;
    fo.bulk_q2 = fp.bulk_q2;
    mesh_body = std::make_unique<fe::FeBody>(model, fo, target_mesh(spec, half));
    if (!fp.absorbing)  // without dampers the bottom is held
      for (std::size_t a = 0; a < mesh_body->nodes(); ++a)
        if (mesh_body->z[a] <= -sp.block_depth_m * (1 - 1e-12)) mesh_body->fixed[a] = fe::kNodeFixX | fe::kNodeFixY | fe::kNodeFixZ;
    tie = std::make_unique<coupling::TiedFeBody>(*mesh_body, half, 1.0, sp.friction_coefficient);
    if (tier == Tier::sph_fe) {
      const double w = whole_spacings(fp.zone_half_width_m, s), d = whole_spacings(fp.zone_depth_m, s);
      sph::fill_box(solver.particles(), model, s, {-w, w, half ? 0.0 : -w, w, -d, 0.0});
      tie->tie(solver.particles(), 0.75 * s);
    }
    solver.attach(tie.get());
    r.elements = static_cast<long long>(mesh_body->elements());
  }
  r.particles = static_cast<long long>(solver.particles().n_real);
  auto lost_mass = [&] {
    return (solver.failed_mass() + (mesh_body ? mesh_body->eroded_mass() : 0.0)) * (half ? 2.0 : 1.0);
  };

  const double R = spec.erodent.radius_m(), V = spec.velocity_m_s;
  const double a = spec.angle_deg * M_PI / 180.0;
  const double ux = std::cos(a), uz = -std::sin(a);
  const double gap = 0.1 * s;
  auto launch = [&](std::size_t k) {
    RigidSphere b;
    b.radius = R;
    b.mass = spec.erodent.mass_kg();
    // Centre at first contact: above the aim point; back off along the path by the gap.
    const double back = gap / std::sin(a);
    b.x = offsets[k].first - ux * back;
    b.y = offsets[k].second;
    b.z = R - uz * back;
    b.vx = V * ux;
    b.vz = V * uz;
    return solver.add_sphere(b);
  };

  std::size_t current = launch(0);
  solver.initialize();
  // A bound on the run: far beyond any contact (Hertz-like duration x 50 per impact).
  const double t_contact_scale = 10.0 * R / V;
  const double t_max = 50.0 * t_contact_scale * offsets.size();
  double t_last_contact = -1, worst_error = 0;
  std::size_t impacts_done = 0;
  double prev_failed = 0;
  while (true) {
    const sph::StepStatus st = solver.step();
    worst_error = std::max(worst_error, std::fabs(solver.energy().balance_error()));
    if (!st.ok) {
      r.status = CaseStatus::unstable;
      char buf[160];
      std::snprintf(buf, sizeof buf, " at t = %.4g s (step %ld)", solver.time(), solver.steps());
      r.diagnostics += st.reason + buf;
      break;
    }
    if ((solver.steps() & 255) == 0 && observer.cancelled()) {
      r.status = CaseStatus::failed;
      r.diagnostics += "cancelled";
      break;
    }
    RigidSphere& b = solver.spheres()[current];
    if (b.touched && t_last_contact < 0 && current + 1 == offsets.size()) t_last_contact = b.first_contact_time;
    // Left contact: touched, no contact now and moving away from the surface.
    const bool departed = b.touched && !b.in_contact && (b.vz > 0 || solver.time() > b.last_contact_time + t_contact_scale);
    if (departed && impacts_done == current) {
      ImpactResult im;
      im.contact_duration_s = b.last_contact_time - b.first_contact_time;
      im.peak_force_n = b.peak_force;
      im.rebound_speed_m_s = std::sqrt(b.vx * b.vx + b.vy * b.vy + b.vz * b.vz);
      im.rebound_angle_deg = std::atan2(b.vz, std::hypot(b.vx, b.vy)) * 180.0 / M_PI;
      im.max_indentation_m = b.max_indentation;
      im.offset_x_m = offsets[current].first;
      im.offset_y_m = offsets[current].second;
      const double failed = lost_mass();
      im.mass_loss_kg = failed - prev_failed;
      prev_failed = failed;
      im.crater_depth_m = crater_depth(solver.particles(), mesh_body.get());
      r.impacts.push_back(im);
      r.cumulative_mass_loss_kg.push_back(failed);
      r.cumulative_detached_mass_kg.push_back(solver.detached_mass() * (half ? 2.0 : 1.0));
      b.active = false;  // out of contact for good; its energy stays in the ledger as it left
      ++impacts_done;
      if (impacts_done < offsets.size()) current = launch(impacts_done);
    }
    const bool all_done = impacts_done == offsets.size();
    if (all_done && solver.time() >= sp.end_time_factor * t_last_contact) break;
    if (solver.time() > t_max) {
      r.status = CaseStatus::failed;
      r.diagnostics += "a sphere did not leave the target before the time bound";
      break;
    }
  }
  r.steps = solver.steps();
  r.energy_balance_error = worst_error;
  {
    const sph::EnergyLedger& e = solver.energy();
    const double lost = e.initial - e.kinetic_spheres;
    const double gained = e.kinetic_target + e.internal + e.viscous + e.artificial_stress + e.hourglass + e.contact +
                          e.boundary + e.eroded;
    if (lost > 0) r.energy_transfer_error = (gained - lost) / lost;
    if (mesh_body && mesh_body->internal_energy() > 0)
      r.hourglass_energy_ratio = mesh_body->energy().hourglass / mesh_body->internal_energy();
  }
  r.crater_depth_m = crater_depth(solver.particles(), mesh_body.get());
  r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace erosion
