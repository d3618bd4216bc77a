#include "scene/discrete_impacts.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include <memory>
#include <stdexcept>

#include "api/impact_pattern.hpp"
#include "scene/case_outputs.hpp"
#include "scene/scene_plan.hpp"
#include "scene/snapshot_builder.hpp"
#include "coupling/tied_fe_body.hpp"
#include "fe/fe_body.hpp"
#include "sph/lattice.hpp"
#include "sph/sph_solver.hpp"

namespace erosion {

namespace {

using sph::RigidSphere;
using sph::SphSolver;

// The mesh of the fe and sph-fe tiers (zone sizes are whole spacings, so
// that particles fill the hole exactly).
fe::HexMesh target_mesh(const CaseSpec& spec, const ScenePlan& plan, bool half) {
  const SphParams& sp = spec.model.sph;
  const FeParams& fp = spec.model.fe;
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

void record_energy(EnergyHistory& h, double t, const sph::EnergyLedger& e, double scale) {
  h.time_s.push_back(t);
  h.kinetic_spheres.push_back(scale * e.kinetic_spheres);
  h.kinetic_target.push_back(scale * e.kinetic_target);
  h.internal.push_back(scale * e.internal);
  h.contact.push_back(scale * e.contact);
  h.viscous.push_back(scale * (e.viscous + e.artificial_stress));
  h.hourglass.push_back(scale * e.hourglass);
  h.boundary.push_back(scale * e.boundary);
  h.eroded.push_back(scale * e.eroded);
  h.settling.push_back(scale * e.settling);
  h.total.push_back(scale * e.total());
}

// Room for the samples of the expected run and as many again (settling and
// late departures run longer), so that the time loop does not reallocate.
void reserve_energy(EnergyHistory& h, std::size_t n) {
  for (auto* v : {&h.time_s, &h.kinetic_spheres, &h.kinetic_target, &h.internal, &h.contact, &h.viscous,
                  &h.hourglass, &h.boundary, &h.eroded, &h.settling, &h.total})
    v->reserve(n);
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

  const Tier tier = spec.model.tier;
  ScenePlan plan;
  try {
    plan = plan_scene(spec);
  } catch (const std::exception& e) {
    r.status = CaseStatus::failed;
    r.diagnostics = e.what();
    return r;
  }
  if (tier == Tier::sph) {  // the block is the zone, as the spec gives it
    plan.zone_half_width_x_m = plan.zone_half_width_y_m = plan.block_half_width_m = sp.block_half_width_m;
    plan.zone_depth_m = plan.block_depth_m = sp.block_depth_m;
    plan.aim_shift_x_m = 0;
    plan.clearance_time_s = 2.0 * std::min(sp.block_half_width_m, sp.block_depth_m) / plan.wave_speed_m_s;
    plan.summary = "sph block as given";
  }
  auto offsets = impact_offsets(spec.impacts);
  for (auto& o : offsets) o.first += plan.aim_shift_x_m;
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
  opt.damage_radius = sp.damage_radius_m;
  SphSolver solver(model, opt);
  const double s = sp.spacing_m;
  std::unique_ptr<fe::FeBody> mesh_body;
  std::unique_ptr<coupling::TiedFeBody> tie;
  if (tier == Tier::sph) {
    const double w = sp.block_half_width_m, d = sp.block_depth_m;
    sph::fill_box(solver.particles(), model, s, {-w, w, half ? 0.0 : -w, w, -d, 0.0}, -d + 2.0 * s);
  } else {
    const FeParams& fp = spec.model.fe;
    fe::FeOptions fo;
    fo.hourglass = fp.hourglass;
    fo.cfl = fp.mesh_cfl;
    fo.bulk_q1 = fp.bulk_q1;
    fo.bulk_q2 = fp.bulk_q2;
    fe::HexMesh mesh;
    try {
      mesh = target_mesh(spec, plan, half);
    } catch (const std::exception& e) {
      r.status = CaseStatus::failed;
      r.diagnostics = std::string("scene: ") + e.what();
      return r;
    }
    mesh_body = std::make_unique<fe::FeBody>(model, fo, std::move(mesh));
    if (!fp.absorbing)  // without dampers the bottom is held
      for (std::size_t a = 0; a < mesh_body->nodes(); ++a)
        if (mesh_body->z[a] <= -plan.block_depth_m * (1 - 1e-12)) mesh_body->fixed[a] = fe::kNodeFixX | fe::kNodeFixY | fe::kNodeFixZ;
    tie = std::make_unique<coupling::TiedFeBody>(*mesh_body, half, 1.0, sp.friction_coefficient);
    if (tier == Tier::sph_fe) {
      const double wx = plan.zone_half_width_x_m, wy = plan.zone_half_width_y_m, d = plan.zone_depth_m;
      sph::fill_box(solver.particles(), model, s, {-wx, wx, half ? 0.0 : -wy, wy, -d, 0.0});
      tie->tie(solver.particles(), 0.75 * s);
    }
    solver.attach(tie.get());
    r.elements = static_cast<long long>(mesh_body->elements());
  }
  r.particles = static_cast<long long>(solver.particles().n_real);
  auto lost_mass = [&] {
    return (solver.failed_mass() + (mesh_body ? mesh_body->eroded_mass() : 0.0)) * (half ? 2.0 : 1.0);
  };

  // The search range of the crater measures: the zone and a few spacings around it.
  auto view = [&](const std::vector<std::uint8_t>& on_target) {
    TargetView v;
    v.particles = &solver.particles();
    v.attached = &on_target;
    v.body = mesh_body.get();
    v.spacing = s;
    v.x_lo = -plan.zone_half_width_x_m - 4 * s;
    v.x_hi = plan.zone_half_width_x_m + 4 * s;
    v.y_hi = plan.zone_half_width_y_m + 4 * s;
    v.mirrored = half;
    return v;
  };
  const double R = spec.erodent.radius_m(), V = spec.velocity_m_s;
  const double a = spec.angle_deg * M_PI / 180.0;
  const double ux = std::cos(a), uz = -std::sin(a);
  // The gap is free flight: 0.1 spacing by default, more only to price that economy.
  const double gap = sp.launch_gap_m > 0 ? sp.launch_gap_m : 0.1 * s;
  auto launch = [&](std::size_t k) {
    RigidSphere b;
    b.radius = R;
    b.mass = spec.erodent.mass_kg();
    // Centre at first contact on the flat surface: above the aim point. Later
    // spheres move on along the path to where they would touch the current
    // surface (a crater, a lip), so that no time goes on free flight. Then
    // back off along the path by the gap.
    double c[3] = {offsets[k].first, offsets[k].second, R};
    if (k > 0) {
      // Every intact particle takes part in the contact, also a piece cut
      // off from the target: the sphere must not start inside one.
      const sph::Particles& p = solver.particles();
      std::vector<std::uint8_t> intact(p.n_real);
      for (std::size_t i = 0; i < p.n_real; ++i) intact[i] = !p.mat.failed[i];
      const double u[3] = {ux, 0.0, uz};
      const double t = distance_to_contact(view(intact), c, u, R, opt.contact_thickness_ratio * s);
      if (std::isfinite(t))
        for (int d = 0; d < 3; ++d) c[d] += t * u[d];
    }
    const double back = gap / std::sin(a);
    b.x = c[0] - ux * back;
    b.y = c[1];
    b.z = c[2] - uz * back;
    b.vx = V * ux;
    b.vz = V * uz;
    return solver.add_sphere(b);
  };

  std::size_t current = launch(0);
  solver.initialize();
  r.scene = {plan.zone_half_width_x_m, plan.zone_half_width_y_m, plan.zone_depth_m,
             plan.block_half_width_m, plan.block_depth_m, s};
  const double scale = half ? 2.0 : 1.0;
  const long long expected_steps =
      plan.end_time_s > 0 ? static_cast<long long>(plan.end_time_s / solver.dt()) : 0;
  {
    char buf[200];
    std::snprintf(buf, sizeof buf, "model: %lld particles, %lld elements, dt %.3g ns, ~%lld steps; ", r.particles,
                  r.elements, 1e9 * solver.dt(), expected_steps);
    observer.note(buf + plan.summary);
  }
  const long long sample_every = std::max(1LL, expected_steps / 400);
  reserve_energy(r.energy, static_cast<std::size_t>(2 * expected_steps / sample_every + 16));
  record_energy(r.energy, solver.time(), solver.energy(), scale);
  const double snapshot_dt = observer.snapshot_interval_s();
  int snapshots = 0;
  double next_snapshot = 0;
  auto take_snapshot = [&] {
    observer.snapshot(build_snapshot(snapshots++, solver.time(), solver.particles(), mesh_body.get(), solver.spheres()));
    next_snapshot = solver.time() + snapshot_dt;
  };
  if (snapshot_dt > 0) take_snapshot();
  // A bound on the run: far beyond any contact (Hertz-like duration x 50 per impact).
  const double t_contact_scale = 10.0 * R / V;
  // Settling: the damping rate is the crater's lowest mode, c_s / R (about
  // half critical for it); waves that would ring for microseconds through
  // the absorbing faces are gone in a few 1/rate. It runs after each impact
  // until the target's kinetic energy (at "equilibrium": plus the energy
  // its out-of-balance forces would give in 1 / rate) is below the
  // tolerance x one sphere's (bounded at 40 / rate), then the next sphere
  // starts from the settled surface; and at the end, before the crater and
  // residual stress are read.
  const double settle_rate =
      sp.settle_rate_per_s > 0 ? sp.settle_rate_per_s
                               : std::sqrt(spec.material.elastic.shear_modulus_pa / spec.material.density_kg_m3) / R;
  const double settle_energy = sp.settle_tolerance * solver.energy().initial;  // initial: the first sphere alone
  const double settle_bound = 40.0 / settle_rate;
  const double t_max = 50.0 * t_contact_scale * offsets.size() + (sp.settle ? settle_bound * offsets.size() : 0.0);
  double t_last_contact = -1, worst_error = 0;
  std::size_t impacts_done = 0;
  double prev_failed = 0;
  bool settling = false, final_settle = false;
  double settle_start = 0, settled_time = 0, settle_unfinished_ke = -1;
  int settles = 0;
  // Only the target is damped: debris (failed particles and intact pieces
  // cut off from the target) flies on, as it would, and leaves the path.
  auto begin_settling = [&] {
    settling = true;
    settle_start = solver.time();
    solver.set_settling(settle_rate, solver.attached());
  };
  auto settled = [&] {  // true (and damping off) once at rest or at the bound
    const double ke = solver.settling_kinetic_energy() +
                      (sp.settle_to_equilibrium ? solver.settling_out_of_balance_energy() : 0.0);
    const bool at_rest = ke <= settle_energy;
    if (!at_rest && solver.time() - settle_start < settle_bound) return false;
    if (!at_rest) settle_unfinished_ke = std::max(settle_unfinished_ke, ke / solver.energy().initial * impacts_done);
    solver.set_settling(0, {});
    settling = false;
    settled_time += solver.time() - settle_start;
    ++settles;
    return true;
  };
  while (true) {
    const sph::StepStatus st = solver.step();
    worst_error = std::max(worst_error, std::fabs(solver.energy().balance_error()));
    if (solver.steps() % sample_every == 0) record_energy(r.energy, solver.time(), solver.energy(), scale);
    if (snapshot_dt > 0 && solver.time() >= next_snapshot) take_snapshot();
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
      im.contact_start_s = b.first_contact_time;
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
      im.crater_depth_m = crater_depth(view(solver.attached()));
      r.impacts.push_back(im);
      r.cumulative_mass_loss_kg.push_back(failed);
      r.cumulative_detached_mass_kg.push_back(solver.detached_mass() * (half ? 2.0 : 1.0));
      b.active = false;  // out of contact for good; its energy stays in the ledger as it left
      ++impacts_done;
      {  // progress of a long case, one line per impact
        char buf[200];
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        std::snprintf(buf, sizeof buf,
                      "impact %zu/%zu left contact at %.3g us (step %ld, %.0f s wall): failed %.4g ug in all",
                      impacts_done, offsets.size(), 1e6 * solver.time(), solver.steps(), wall, 1e9 * failed);
        observer.note(buf);
      }
      if (impacts_done < offsets.size()) {
        if (sp.settle) begin_settling();
        else current = launch(impacts_done);
      }
    }
    if (settling && !final_settle && settled()) current = launch(impacts_done);
    const bool all_done = impacts_done == offsets.size();
    if (all_done && !final_settle && solver.time() >= sp.end_time_factor * t_last_contact) {
      if (!sp.settle) break;
      final_settle = true;
      begin_settling();
    }
    if (final_settle && settled()) break;
    // A sphere still in contact ten expected contact times (and at least the
    // time to cross ten radii) after it first touched has sunk into the
    // target: the model has lost the answer. (The ODE estimate alone is far
    // too short for an elastic target.)
    const double embedded_after = std::max(10.0 * plan.contact_time_s, t_contact_scale);
    if (b.touched && b.in_contact && solver.time() - b.first_contact_time > embedded_after) {
      r.status = CaseStatus::unstable;
      char buf[200];
      std::snprintf(buf, sizeof buf,
                    "sphere %zu embedded: still in contact %.3g us after it first touched (bound %.3g us, 10 x the "
                    "expected contact) at t = %.4g s",
                    current + 1, 1e6 * (solver.time() - b.first_contact_time), 1e6 * embedded_after, solver.time());
      r.diagnostics += buf;
      break;
    }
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
                          e.boundary + e.eroded + e.settling;
    if (lost > 0) r.energy_transfer_error = (gained - lost) / lost;
    if (mesh_body && mesh_body->internal_energy() > 0)
      r.hourglass_energy_ratio = mesh_body->energy().hourglass / mesh_body->internal_energy();
  }
  record_energy(r.energy, solver.time(), solver.energy(), scale);
  if (snapshot_dt > 0) take_snapshot();  // the last state, also of a case that went unstable
  if (r.status == CaseStatus::ok) {
    const std::vector<std::uint8_t> on_target = solver.attached();
    const TargetView v = view(on_target);
    r.crater_depth_m = crater_depth(v);
    crater_profile(v, r.crater_profile_x_m, r.crater_profile_z_m);
    double x_deepest = 0, z_deepest = 0;
    for (std::size_t i = 0; i < r.crater_profile_x_m.size(); ++i)
      if (r.crater_profile_z_m[i] < z_deepest) {
        z_deepest = r.crater_profile_z_m[i];
        x_deepest = r.crater_profile_x_m[i];
      }
    residual_stress_profile(v, x_deepest, r.residual_depth_m, r.residual_sigma_x_pa);
    if (settles > 0) {
      char buf[200];
      std::snprintf(buf, sizeof buf, "settled %d times, %.3g us in all; ", settles, 1e6 * settled_time);
      r.diagnostics += buf;
    }
    if (settle_unfinished_ke >= 0) {
      char buf[200];
      std::snprintf(buf, sizeof buf,
                    "settling stopped at its bound with target %s energy %.3g x one sphere's (tolerance %.3g); ",
                    sp.settle_to_equilibrium ? "kinetic + out-of-balance" : "kinetic", settle_unfinished_ke,
                    sp.settle_tolerance);
      r.diagnostics += buf;
    }
    // Time spent settling does not count: there the damping takes out
    // what the faces would reflect.
    if (solver.time() - settled_time > plan.clearance_time_s) {
      char buf[200];
      std::snprintf(buf, sizeof buf,
                    "run ended at %.3g us (settling not counted), after waves reflected off the outer faces "
                    "could return (%.3g us); ",
                    1e6 * (solver.time() - settled_time), 1e6 * plan.clearance_time_s);
      r.diagnostics += buf;
    }
  }
  r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace erosion
