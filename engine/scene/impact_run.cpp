#include "scene/impact_run.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "scene/active_region.hpp"
#include "scene/impact_pattern.hpp"
#include "scene/snapshot_builder.hpp"

namespace erosion {

namespace {

void append_energy(EnergyHistory& h, double t, const EnergyLedger& e, double scale) {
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

ImpactRun::ImpactRun(const CaseSpec& spec, Observer& observer)
    : spec_(spec), observer_(observer), start_(std::chrono::steady_clock::now()) {
  r_.impacting_mass_per_impact_kg = spec.erodent.mass_kg();
}

bool ImpactRun::plan_scene() {
  const SphParams& sp = spec_.model.sph;
  try {
    plan_ = erosion::plan_scene(spec_);
  } catch (const std::exception& e) {
    r_.status = CaseStatus::failed;
    r_.diagnostics = e.what();
    return false;
  }
  if (spec_.model.tier == Tier::sph) {  // the block is the zone, as the spec gives it
    plan_.zone_half_width_x_m = plan_.zone_half_width_y_m = plan_.block_half_width_m = sp.block_half_width_m;
    plan_.zone_depth_m = plan_.block_depth_m = sp.block_depth_m;
    plan_.aim_shift_x_m = 0;
    plan_.clearance_time_s = 2.0 * std::min(sp.block_half_width_m, sp.block_depth_m) / plan_.wave_speed_m_s;
    plan_.summary = "sph block as given";
  }
  offsets_ = impact_offsets(spec_.impacts, plan_.patch_side_m);
  for (auto& o : offsets_) o.first += plan_.aim_shift_x_m;
  half_ = sp.half_model;
  for (const auto& o : offsets_)
    if (o.second != 0.0) half_ = false;
  if (sp.half_model && !half_) r_.diagnostics += "aim points off the symmetry plane: full model used; ";
  scale_ = half_ ? 2.0 : 1.0;
  return true;
}

bool ImpactRun::build_model() {
  try {
    model_ = build_target_model(spec_, plan_, half_);
  } catch (const std::exception& e) {
    r_.status = CaseStatus::failed;
    r_.diagnostics = std::string("scene: ") + e.what();
    return false;
  }
  r_.elements = model_.element_count();
  r_.particles = model_.particle_count();
  return true;
}

void ImpactRun::launch_sphere() {
  const double R = spec_.erodent.radius_m(), V = spec_.velocity_m_s;
  const double a = spec_.angle_deg * M_PI / 180.0;
  const double ux = std::cos(a), uz = -std::sin(a);
  const double s = model_.spacing;
  // The gap is free flight: 0.1 spacing by default, more only to price that economy.
  const double gap = spec_.model.sph.launch_gap_m > 0 ? spec_.model.sph.launch_gap_m : 0.1 * s;
  const std::size_t k = impacts_done_;
  RigidSphere b;
  b.radius = R;
  b.mass = spec_.erodent.mass_kg();
  // Centre at first contact on the flat surface: above the aim point. Later
  // spheres move on along the path to where they would touch the current
  // surface (a crater, a lip), so that no time goes on free flight. Then
  // back off along the path by the gap.
  double c[3] = {offsets_[k].first, offsets_[k].second, R};
  if (k > 0) {
    // Every intact particle takes part in the contact, also a piece cut
    // off from the target: the sphere must not start inside one.
    std::vector<std::uint8_t> intact;
    if (model_.particles) {
      const sph::Particles& p = model_.particles->particles();
      intact.resize(p.n_real);
      for (std::size_t i = 0; i < p.n_real; ++i) intact[i] = !p.mat.failed[i];
    }
    const double u[3] = {ux, 0.0, uz};
    const double thickness = ContactOptions{}.particle_thickness_ratio * s;
    const double t = distance_to_contact(view(intact), c, u, R, thickness);
    if (std::isfinite(t))
      for (int d = 0; d < 3; ++d) c[d] += t * u[d];
  }
  const double back = gap / std::sin(a);
  b.x = c[0] - ux * back;
  b.y = c[1];
  b.z = c[2] - uz * back;
  b.vx = V * ux;
  b.vz = V * uz;
  current_ = loop().add_sphere(b);
  if (!started_) start();
  hold_outside_active_region();
}

void ImpactRun::hold_outside_active_region() {
  const double margin = spec_.model.sph.active_region_margin_radii;
  if (margin < 0) return;
  const RegionBox box = active_region_box(plan_, offsets_[current_].first, offsets_[current_].second, margin);
  std::vector<std::uint8_t> particles, nodes;
  std::size_t n_particles = 0, n_elements = 0;
  if (model_.particles) {
    const sph::Particles& p = model_.particles->particles();
    particles = held_outside(box, p.x.data(), p.y.data(), p.n_real);
    // Debris is never held: a piece cut off from the target may lie anywhere
    // on the sphere's path, and the sphere must be able to push it away.
    const std::vector<std::uint8_t> attached = on_target();
    for (std::size_t i = 0; i < p.n_real; ++i) particles[i] = particles[i] && attached[i];
    n_particles = p.n_real;
  }
  if (model_.mesh) {
    nodes = held_outside(box, model_.mesh->x.data(), model_.mesh->y.data(), model_.mesh->nodes());
    n_elements = model_.mesh->elements();
  }
  loop().set_held(std::move(particles), nodes);
  const std::size_t moving = model_.particles ? model_.particles->moving_count() : 0;
  const std::size_t computed = model_.mesh ? model_.mesh->computed_elements() : 0;
  moving_fraction_sum_ += static_cast<double>(moving + computed) / static_cast<double>(n_particles + n_elements);
  ++regions_;
  if (current_ == 0) {
    char buf[240];
    std::snprintf(buf, sizeof buf,
                  "active region %.0f x %.0f um around each crater (margin %.3g contact radii): impact 1 steps %zu of "
                  "%zu particles and %zu of %zu elements",
                  1e6 * (box.x1 - box.x0), 1e6 * (box.y1 - box.y0), margin, moving, n_particles, computed, n_elements);
    observer_.note(buf);
  }
}

void ImpactRun::start() {
  started_ = true;
  ExplicitLoop& loop = *model_.loop;
  loop.initialize();
  const long long expected_steps = plan_.end_time_s > 0 ? static_cast<long long>(plan_.end_time_s / loop.dt()) : 0;
  {
    char buf[200];
    std::snprintf(buf, sizeof buf, "model: %lld particles, %lld elements, dt %.3g ns, ~%lld steps; ", r_.particles,
                  r_.elements, 1e9 * loop.dt(), expected_steps);
    observer_.note(buf + plan_.summary);
  }
  // About 400 samples over the run; a patch of many impacts about 20 per
  // contact, so that its sampling does not depend on the impact count (an
  // extended case samples as one run with that many impacts from the start).
  const long long per_contact = static_cast<long long>(plan_.contact_time_s / loop.dt());
  sample_every_ = spec_.impacts.pattern == ImpactPattern::patch ? std::max(1LL, per_contact / 20)
                                                                : std::max(1LL, expected_steps / 400);
  reserve_energy(r_.energy, static_cast<std::size_t>(2 * expected_steps / sample_every_ + 16));
  record_energy();
  snapshot_dt_ = observer_.snapshot_interval_s();
  if (snapshot_dt_ > 0) take_snapshot();
  start_bounds();
}

void ImpactRun::start_bounds() {
  const ExplicitLoop& loop = *model_.loop;
  const double R = spec_.erodent.radius_m(), V = spec_.velocity_m_s;
  // A bound on the run: far beyond any contact (Hertz-like duration x 50 per impact).
  t_contact_scale_ = 10.0 * R / V;
  // Settling: the damping rate is the crater's lowest mode, c_s / R (about
  // half critical for it); waves that would ring for microseconds through
  // the absorbing faces are gone in a few 1/rate. It runs after each impact
  // until the target's kinetic energy (at "equilibrium": plus the energy
  // its out-of-balance forces would give in 1 / rate) is below the
  // tolerance x one sphere's (bounded at 40 / rate), then the next sphere
  // starts from the settled surface; and at the end, before the crater and
  // residual stress are read.
  const SphParams& sp = spec_.model.sph;
  settle_rate_ = sp.settle_rate_per_s > 0 ? sp.settle_rate_per_s : model_.material.shear_wave_speed() / R;
  settle_energy_ = sp.settle_tolerance * loop.energy().initial;  // initial: the first sphere alone
  settle_bound_ = 40.0 / settle_rate_;
  r_.loss_quantum_kg = spec_.material.density_kg_m3 * model_.spacing * model_.spacing * model_.spacing * scale_;
  r_.scene = {plan_.zone_half_width_x_m, plan_.zone_half_width_y_m, plan_.zone_depth_m,
              plan_.block_half_width_m, plan_.block_depth_m, model_.spacing};
  t_max_ = 50.0 * t_contact_scale_ * offsets_.size() + (sp.settle ? settle_bound_ * offsets_.size() : 0.0);
}

bool ImpactRun::advance() {
  ExplicitLoop& loop = *model_.loop;
  const StepStatus st = loop.step();
  worst_error_ = std::max(worst_error_, std::fabs(loop.energy().balance_error()));
  if (loop.steps() % sample_every_ == 0) record_energy();
  if (snapshot_dt_ > 0 && loop.time() >= next_snapshot_) take_snapshot();
  if (!st.ok) {
    r_.status = CaseStatus::unstable;
    char buf[160];
    std::snprintf(buf, sizeof buf, " at t = %.4g s (step %ld)", loop.time(), loop.steps());
    r_.diagnostics += st.reason + buf;
    return false;
  }
  if ((loop.steps() & 255) == 0 && observer_.cancelled()) {
    r_.status = CaseStatus::failed;
    r_.diagnostics += "cancelled";
    return false;
  }
  return true;
}

bool ImpactRun::within_bounds() {
  const ExplicitLoop& loop = *model_.loop;
  const RigidSphere& b = loop.spheres()[current_];
  // A sphere still in contact ten expected contact times (and at least the
  // time to cross ten radii) after it first touched has sunk into the
  // target: the model has lost the answer. (The ODE estimate alone is far
  // too short for an elastic target.)
  const double embedded_after = std::max(10.0 * plan_.contact_time_s, t_contact_scale_);
  if (b.touched && b.in_contact && loop.time() - b.first_contact_time > embedded_after) {
    r_.status = CaseStatus::unstable;
    char buf[200];
    std::snprintf(buf, sizeof buf,
                  "sphere %zu embedded: still in contact %.3g us after it first touched (bound %.3g us, 10 x the "
                  "expected contact) at t = %.4g s",
                  current_ + 1, 1e6 * (loop.time() - b.first_contact_time), 1e6 * embedded_after, loop.time());
    r_.diagnostics += buf;
    return false;
  }
  if (loop.time() > t_max_) {
    r_.status = CaseStatus::failed;
    r_.diagnostics += "a sphere did not leave the target before the time bound";
    return false;
  }
  return true;
}

void ImpactRun::note_last_contact() {
  const RigidSphere& b = model_.loop->spheres()[current_];
  if (b.touched && t_last_contact_ < 0 && current_ + 1 == offsets_.size()) t_last_contact_ = b.first_contact_time;
}

bool ImpactRun::departed() const {
  // Touched, no contact now and moving away from the surface (or long past its last contact).
  const RigidSphere& b = model_.loop->spheres()[current_];
  return b.touched && !b.in_contact && (b.vz > 0 || model_.loop->time() > b.last_contact_time + t_contact_scale_);
}

bool ImpactRun::run_to_separation() {
  while (true) {
    if (!advance()) return false;
    note_last_contact();
    if (departed()) {
      measure_impact();
      return true;
    }
    if (!within_bounds()) return false;
  }
}

void ImpactRun::measure_impact() {
  ExplicitLoop& loop = *model_.loop;
  RigidSphere& b = loop.spheres()[current_];
  ImpactResult im;
  im.contact_start_s = b.first_contact_time;
  im.contact_duration_s = b.last_contact_time - b.first_contact_time;
  im.peak_force_n = b.peak_force;
  im.rebound_speed_m_s = std::sqrt(b.vx * b.vx + b.vy * b.vy + b.vz * b.vz);
  im.rebound_angle_deg = std::atan2(b.vz, std::hypot(b.vx, b.vy)) * 180.0 / M_PI;
  im.max_indentation_m = b.max_indentation;
  im.offset_x_m = offsets_[current_].first;
  im.offset_y_m = offsets_[current_].second;
  const double lost = lost_mass();
  im.mass_loss_kg = lost - prev_lost_;
  prev_lost_ = lost;
  im.crater_depth_m = crater_depth(view(on_target()));
  // A crater that reaches the bottom of what can deform (the sph block's held
  // layers, the SPH zone's tied bottom or the fine zone) measures the model,
  // not the material: say so once, with the impact.
  const double floor_depth = spec_.model.tier == Tier::sph ? plan_.block_depth_m - 2.0 * model_.spacing
                                                           : plan_.zone_depth_m;
  if (!floor_reached_ && im.crater_depth_m > floor_depth - 2.0 * model_.spacing) {
    floor_reached_ = true;
    char buf[220];
    std::snprintf(buf, sizeof buf,
                  "impact %zu: the crater (%.0f um) reached within 2 spacings of the %s (%.0f um down): the model is "
                  "too shallow for this many impacts; ",
                  impacts_done_ + 1, 1e6 * im.crater_depth_m,
                  spec_.model.tier == Tier::sph ? "held bottom layers" : "zone's bottom", 1e6 * floor_depth);
    r_.diagnostics += buf;
  }
  r_.impacts.push_back(im);
  r_.cumulative_mass_loss_kg.push_back(lost);
  // Fragments: intact pieces off the target. They stay in the model: they
  // interact with the target and with the next spheres (launch_sphere),
  // are not damped by the settling, and a piece that bonds to the target
  // again counts as target again; the note below says when that happened.
  const sph::Clusters pieces = model_.particles ? model_.particles->clusters() : sph::Clusters{};
  const double detached = pieces.fragment_mass * scale_;
  if (!r_.cumulative_detached_mass_kg.empty() && detached < r_.cumulative_detached_mass_kg.back() - 0.5 * r_.loss_quantum_kg) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "impact %zu: %.3g ug of fragments bonded to the target again; ", impacts_done_ + 1,
                  1e9 * (r_.cumulative_detached_mass_kg.back() - detached));
    r_.diagnostics += buf;
  }
  r_.cumulative_detached_mass_kg.push_back(detached);
  r_.impacts.back().fragments = pieces.fragments;
  b.active = false;  // out of contact for good; its energy stays in the ledger as it left
  ++impacts_done_;
  // Progress of a long case, one line per impact.
  char buf[200];
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  std::snprintf(buf, sizeof buf, "impact %zu/%zu left contact at %.3g us (step %ld, %.0f s wall): failed %.4g ug in all",
                impacts_done_, offsets_.size(), 1e6 * loop.time(), loop.steps(), wall, 1e9 * lost);
  observer_.note(buf);
}

bool ImpactRun::settle() {
  if (!spec_.model.sph.settle) return true;
  begin_settling();
  while (!settled()) {
    if (!within_bounds()) return false;
    if (!advance()) return false;
    note_last_contact();
  }
  return true;
}

void ImpactRun::begin_settling() {
  // Only the target is damped: debris (failed particles and intact pieces
  // cut off from the target) flies on, as it would, and leaves the path.
  settling_ = true;
  settle_start_ = model_.loop->time();
  model_.loop->set_settling(settle_rate_, on_target());
}

bool ImpactRun::settled() {
  ExplicitLoop& loop = *model_.loop;
  const bool equilibrium = spec_.model.sph.settle_to_equilibrium;
  const double ke = loop.settling_kinetic_energy() + (equilibrium ? loop.settling_out_of_balance_energy() : 0.0);
  const bool at_rest = ke <= settle_energy_;
  if (!at_rest && loop.time() - settle_start_ < settle_bound_) return false;
  if (!at_rest)
    settle_unfinished_ke_ = std::max(settle_unfinished_ke_, ke / loop.energy().initial * impacts_done_);
  loop.set_settling(0, {});
  settling_ = false;
  settled_time_ += loop.time() - settle_start_;
  ++settles_;
  return true;
}

bool ImpactRun::run_to_end_rule() {
  const ExplicitLoop& loop = *model_.loop;
  // Same-point impacts: end_time_factor x the last sphere's first contact
  // (the reference study's rule). A patch of many impacts settles after the
  // last one like after every other, so end_time_factor contact times after
  // that contact: x the time of the last of 30 impacts was 43 % of a run.
  const double factor = spec_.model.sph.end_time_factor;
  const double t_end = spec_.impacts.pattern == ImpactPattern::patch
                           ? t_last_contact_ + factor * plan_.contact_time_s
                           : factor * t_last_contact_;
  while (loop.time() < t_end) {
    if (!within_bounds()) return false;
    if (!advance()) return false;
    note_last_contact();
  }
  return true;
}

void ImpactRun::measure_end() {
  const ExplicitLoop& loop = *model_.loop;
  const std::vector<std::uint8_t> attached = on_target();
  const TargetView v = view(attached);
  r_.crater_depth_m = crater_depth(v);
  const SurfaceShape shape = surface_shape(v);
  r_.lip_height_m = shape.lip_height_m;
  r_.pile_up_volume_m3 = shape.pile_up_volume_m3;
  r_.crater_volume_m3 = shape.crater_volume_m3;
  r_.plastic_volume_m3 = plastic_volume(v, 0.3);
  crater_profile(v, r_.crater_profile_x_m, r_.crater_profile_z_m);
  double x_deepest = 0, z_deepest = 0;
  for (std::size_t i = 0; i < r_.crater_profile_x_m.size(); ++i)
    if (r_.crater_profile_z_m[i] < z_deepest) {
      z_deepest = r_.crater_profile_z_m[i];
      x_deepest = r_.crater_profile_x_m[i];
    }
  residual_stress_profile(v, x_deepest, r_.residual_depth_m, r_.residual_sigma_x_pa);
  if (regions_ > 0) {
    char buf[200];
    std::snprintf(buf, sizeof buf, "active region: %.1f %% of the particles and elements stepped, mean over %d impacts; ",
                  100.0 * moving_fraction_sum_ / regions_, regions_);
    r_.diagnostics += buf;
  }
  if (model_.particles && loop.steps() > 0) {  // (the list's cost: a build every few steps while particles fly)
    char buf[160];
    std::snprintf(buf, sizeof buf, "SPH neighbour list built %zu times in %ld steps; ", model_.particles->list_builds(),
                  static_cast<long>(loop.steps()));
    r_.diagnostics += buf;
  }
  if (model_.mesh && model_.mesh->subcycled() && loop.steps() > 0) {
    const fe::FeBody& mesh = *model_.mesh;
    std::string levels;
    for (std::size_t n : mesh.elements_per_level()) levels += (levels.empty() ? "" : "/") + std::to_string(n);
    char buf[240];
    std::snprintf(buf, sizeof buf, "subcycled mesh: %.0f element updates per step of %zu elements (at the end, "
                  "elements per level %s); ", mesh.element_updates() / static_cast<double>(loop.steps()),
                  mesh.elements(), levels.c_str());
    r_.diagnostics += buf;
  }
  if (settles_ > 0) {
    char buf[200];
    std::snprintf(buf, sizeof buf, "settled %d times, %.3g us in all; ", settles_, 1e6 * settled_time_);
    r_.diagnostics += buf;
  }
  if (settle_unfinished_ke_ >= 0) {
    char buf[200];
    std::snprintf(buf, sizeof buf,
                  "settling stopped at its bound with target %s energy %.3g x one sphere's (tolerance %.3g); ",
                  spec_.model.sph.settle_to_equilibrium ? "kinetic + out-of-balance" : "kinetic",
                  settle_unfinished_ke_, spec_.model.sph.settle_tolerance);
    r_.diagnostics += buf;
  }
  // Time spent settling does not count: there the damping takes out what
  // the faces would reflect.
  if (loop.time() - settled_time_ > plan_.clearance_time_s) {
    char buf[200];
    std::snprintf(buf, sizeof buf,
                  "run ended at %.3g us (settling not counted), after waves reflected off the outer faces "
                  "could return (%.3g us); ",
                  1e6 * (loop.time() - settled_time_), 1e6 * plan_.clearance_time_s);
    r_.diagnostics += buf;
  }
}

CaseResult ImpactRun::run() {
  if (!plan_scene() || !build_model()) return r_;
  bool resumed = restore_checkpoint();
  if (!resumed) launch_sphere();
  while (resumed || run_to_separation()) {
    if (!resumed) save_checkpoint();
    resumed = false;
    if (impacts_done_ == offsets_.size()) {
      if (run_to_end_rule()) settle();
      break;
    }
    if (!settle()) break;
    launch_sphere();
    if (!within_bounds()) break;
  }
  // The totals, also of a case that stopped early.
  const ExplicitLoop& loop = *model_.loop;
  r_.steps = loop.steps();
  r_.phase_times = loop.phase_times();
  r_.energy_balance_error = worst_error_;
  {
    const EnergyLedger& e = loop.energy();
    const double lost = e.initial - e.kinetic_spheres;
    const double gained = e.kinetic_target + e.internal + e.viscous + e.artificial_stress + e.hourglass + e.contact +
                          e.boundary + e.eroded + e.settling;
    if (lost > 0) r_.energy_transfer_error = (gained - lost) / lost;
    // Against the peak of the mesh's internal energy, not its end value: an
    // elastic rebound gives its strain energy back, and the end value near
    // zero would make any hourglass work look like thousands of per cent.
    const double internal = model_.mesh ? std::max(peak_mesh_internal_, model_.mesh->internal_energy()) : 0.0;
    if (internal > 0) r_.hourglass_energy_ratio = model_.mesh->energy().hourglass / internal;
  }
  // Hourglass control holding more than 10 % of the mesh's internal energy
  // (the criterion LS-DYNA users are taught is 5-10 %): the mesh's answer is suspect.
  if (r_.hourglass_energy_ratio > kHourglassWarningRatio) {
    char buf[200];
    std::snprintf(buf, sizeof buf,
                  "hourglass energy %.1f %% of the mesh's peak internal energy (above %.0f %%: the mesh's answer is "
                  "suspect); ",
                  100 * r_.hourglass_energy_ratio, 100 * kHourglassWarningRatio);
    // An unstable case's diagnostic comes first and has no separator of its own.
    if (!r_.diagnostics.empty() && r_.diagnostics.back() != ' ') r_.diagnostics += "; ";
    r_.diagnostics += buf;
  }
  record_energy();
  if (snapshot_dt_ > 0) take_snapshot();  // the last state, also of a case that went unstable
  if (r_.status == CaseStatus::ok) measure_end();
  r_.wall_time_s = wall_before_ + std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  return r_;
}

// ------------------------------------------------------------ checkpoints

bool ImpactRun::checkpoints_on() const {
  // Long cases only (random aim points), not with ParaView snapshots (their
  // series would restart) nor non-local damage (its averaging state is not archived).
  return observer_.wants_checkpoints() && spec_.impacts.random() && observer_.snapshot_interval_s() <= 0 &&
         spec_.model.sph.damage_radius_m <= 0;
}

void ImpactRun::save_checkpoint() {
  if (!checkpoints_on()) return;
  StateArchive a(StateArchive::Mode::save);
  archive(a);
  observer_.save_checkpoint(a);
}

bool ImpactRun::restore_checkpoint() {
  if (!checkpoints_on()) return false;
  StateArchive a(StateArchive::Mode::load);
  if (!observer_.load_checkpoint(a)) return false;
  // The same model, or the checkpoint is of another case: the sizes the plan made.
  auto same = [&](const char* key, double value) {
    const auto it = a.f64.find(std::string("run/") + key);
    return it != a.f64.end() && it->second.size() == 1 && it->second[0] == value;
  };
  const auto done = a.i64.find("run/impacts_done");
  const bool fits = done != a.i64.end() && done->second.size() == 1 && done->second[0] >= 1 &&
                    static_cast<std::size_t>(done->second[0]) <= offsets_.size();
  if (!fits || !same("model_particles", static_cast<double>(r_.particles)) ||
      !same("model_elements", static_cast<double>(r_.elements)) ||
      !same("block_half_width_m", plan_.block_half_width_m) || !same("block_depth_m", plan_.block_depth_m) ||
      !same("zone_half_width_x_m", plan_.zone_half_width_x_m) || !same("zone_depth_m", plan_.zone_depth_m)) {
    observer_.note("checkpoint not used: it is of another model or of more impacts than this case has");
    return false;
  }
  // The static parts of the loop as a fresh start makes them, then the state over them.
  ExplicitLoop& loop = *model_.loop;
  loop.initialize();
  start_bounds();  // the bounds of this case's count; the settling threshold comes from the archive
  started_ = true;
  try {
    archive(a);
  } catch (const std::exception& e) {  // a damaged file: the model is half overwritten, so the case stops
    r_.status = CaseStatus::failed;
    r_.diagnostics += std::string("checkpoint unreadable (delete it to run from the start): ") + e.what();
    throw std::runtime_error(r_.diagnostics);
  }
  // Extended beyond the saved case: its last sphere is not this case's last.
  if (impacts_done_ < offsets_.size()) t_last_contact_ = -1;
  char buf[160];
  std::snprintf(buf, sizeof buf, "resumed from the checkpoint after impact %zu/%zu (t = %.4g us)", impacts_done_,
                offsets_.size(), 1e6 * loop.time());
  observer_.note(buf);
  return true;
}

void ImpactRun::archive(StateArchive& a) {
  a.scope("run");
  double particles = static_cast<double>(r_.particles), elements = static_cast<double>(r_.elements);
  double bw = plan_.block_half_width_m, bd = plan_.block_depth_m, zw = plan_.zone_half_width_x_m,
         zd = plan_.zone_depth_m;
  a.field("model_particles", particles);
  a.field("model_elements", elements);
  a.field("block_half_width_m", bw);
  a.field("block_depth_m", bd);
  a.field("zone_half_width_x_m", zw);
  a.field("zone_depth_m", zd);
  a.field("impacts_done", impacts_done_);
  a.field("current", current_);
  a.field("t_last_contact", t_last_contact_);
  a.field("worst_error", worst_error_);
  a.field("peak_mesh_internal", peak_mesh_internal_);
  a.field("prev_lost", prev_lost_);
  std::int64_t every = sample_every_;
  a.field("sample_every", every);
  sample_every_ = every;
  a.field("settle_energy", settle_energy_);  // from the first sphere's energy, not the ledger's sum
  a.field("settled_time", settled_time_);
  a.field("settle_unfinished_ke", settle_unfinished_ke_);
  a.field("settles", settles_);
  a.field("floor_reached", floor_reached_);
  if (spec_.model.sph.active_region_margin_radii >= 0) {  // (only then: older checkpoints keep loading)
    a.field("moving_fraction_sum", moving_fraction_sum_);
    a.field("regions", regions_);
  }
  double wall = wall_before_ + std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  a.field("wall_s", wall);
  if (!a.saving()) {
    wall_before_ = wall;
    start_ = std::chrono::steady_clock::now();
  }
  // The result so far: per impact, the cumulative masses, the energy history, the notes.
  a.field("diagnostics", r_.diagnostics);
  a.field("cumulative_mass_loss_kg", r_.cumulative_mass_loss_kg);
  a.field("cumulative_detached_mass_kg", r_.cumulative_detached_mass_kg);
  std::size_t n = r_.impacts.size();
  a.field("impacts", n);
  r_.impacts.resize(n);
  auto column = [&](const char* name, double ImpactResult::*member) {
    std::vector<double> v(n);
    for (std::size_t i = 0; i < n; ++i) v[i] = r_.impacts[i].*member;
    a.field(std::string("impact_") + name, v);
    for (std::size_t i = 0; i < n; ++i) r_.impacts[i].*member = v.at(i);
  };
  column("contact_start_s", &ImpactResult::contact_start_s);
  column("contact_duration_s", &ImpactResult::contact_duration_s);
  column("peak_force_n", &ImpactResult::peak_force_n);
  column("rebound_speed_m_s", &ImpactResult::rebound_speed_m_s);
  column("rebound_angle_deg", &ImpactResult::rebound_angle_deg);
  column("crater_depth_m", &ImpactResult::crater_depth_m);
  column("crater_length_m", &ImpactResult::crater_length_m);
  column("displaced_volume_m3", &ImpactResult::displaced_volume_m3);
  column("max_indentation_m", &ImpactResult::max_indentation_m);
  column("mass_loss_kg", &ImpactResult::mass_loss_kg);
  column("fragments", &ImpactResult::fragments);
  column("offset_x_m", &ImpactResult::offset_x_m);
  column("offset_y_m", &ImpactResult::offset_y_m);
  EnergyHistory& h = r_.energy;
  for (auto& [name, v] : {std::pair<const char*, std::vector<double>*>{"time_s", &h.time_s},
                          {"kinetic_spheres", &h.kinetic_spheres}, {"kinetic_target", &h.kinetic_target},
                          {"internal", &h.internal}, {"contact", &h.contact}, {"viscous", &h.viscous},
                          {"hourglass", &h.hourglass}, {"boundary", &h.boundary}, {"eroded", &h.eroded},
                          {"settling", &h.settling}, {"total", &h.total}})
    a.field(std::string("energy_") + name, *v);
  a.scope("");
  model_.loop->archive(a);
}

void ImpactRun::record_energy() {
  append_energy(r_.energy, model_.loop->time(), model_.loop->energy(), scale_);
  if (model_.mesh) peak_mesh_internal_ = std::max(peak_mesh_internal_, model_.mesh->internal_energy());
}

void ImpactRun::take_snapshot() {
  const ExplicitLoop& loop = *model_.loop;
  observer_.snapshot(build_snapshot(snapshots_++, loop.time(),
                                    model_.particles ? &model_.particles->particles() : nullptr, model_.mesh.get(),
                                    loop.spheres(),
                                    spec_.model.sph.failure && spec_.model.sph.failure_model == FailureModel::crack_band));
  next_snapshot_ = loop.time() + snapshot_dt_;
}

TargetView ImpactRun::view(const std::vector<std::uint8_t>& attached) const {
  // The search range of the crater measures: the zone and a few spacings around it.
  const double s = model_.spacing;
  TargetView v;
  v.particles = model_.particles ? &model_.particles->particles() : nullptr;
  v.attached = &attached;
  v.body = model_.mesh.get();
  v.spacing = s;
  v.x_lo = -plan_.zone_half_width_x_m - 4 * s;
  v.x_hi = plan_.zone_half_width_x_m + 4 * s;
  v.y_hi = plan_.zone_half_width_y_m + 4 * s;
  v.mirrored = half_;
  return v;
}

double ImpactRun::lost_mass() const {
  const double failed = model_.particles ? model_.particles->failed_mass() : 0.0;
  return (failed + (model_.mesh ? model_.mesh->eroded_mass() : 0.0)) * scale_;
}

std::vector<std::uint8_t> ImpactRun::on_target() const {
  return model_.particles ? model_.particles->attached() : std::vector<std::uint8_t>{};
}

CaseResult run_discrete_impacts(const CaseSpec& spec, Observer& observer) {
  ImpactRun run(spec, observer);
  return run.run();
}

}  // namespace erosion
