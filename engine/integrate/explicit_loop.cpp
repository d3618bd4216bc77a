#include "integrate/explicit_loop.hpp"

#include <type_traits>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "core/permute.hpp"

namespace erosion {

namespace {
constexpr double kNoLimit = std::numeric_limits<double>::infinity();
}

ExplicitLoop::ExplicitLoop(const MaterialModel& model, const LoopBodies& bodies, const LoopOptions& options)
    : model_(model), b_(bodies), opt_(options) {
  if (!b_.particles && !b_.mesh) throw std::invalid_argument("ExplicitLoop: no particles and no mesh to step");
  if (b_.tie && !(b_.particles && b_.mesh)) throw std::invalid_argument("ExplicitLoop: a tie needs particles and a mesh");
  if (b_.particles && b_.particles->options().symmetry_y != opt_.half_model)
    throw std::invalid_argument("ExplicitLoop: the particles' symmetry plane and the loop's half model disagree");
}

std::size_t ExplicitLoop::add_sphere(const RigidSphere& s) {
  spheres_.push_back(s);
  spheres_.back().active = true;
  own_energy_.initial += (opt_.half_model ? 0.5 : 1.0) * 0.5 * s.mass * (s.vx * s.vx + s.vy * s.vy + s.vz * s.vz);
  max_sphere_speed_ = std::max(max_sphere_speed_, std::sqrt(s.vx * s.vx + s.vy * s.vy + s.vz * s.vz));
  return spheres_.size() - 1;
}

void ExplicitLoop::initialize() {
  sph::SphBody* sph = b_.particles;
  if (b_.tie && b_.mesh->subcycled()) b_.mesh->pin_finest(b_.tie->nodes());  // the tied particles step every step
  if (sph && sph->initialize()) renumber_particles();
  dt_ = sph ? sph->stable_dt() : kNoLimit;  // the contact stiffness needs a step
  // Forces of the initial state (zero stress unless preset): the gradient
  // pass fills the pair cache and the correction C that the stress carries.
  if (sph) {
    sph->refresh_ghosts();
    sph->compute_velocity_gradient();
    sph->store_stress();
    sph->refresh_ghosts();
    sph->compute_forces();
  }
  contact_spheres();
  compute_forces_elements(0.0);  // no material update at dt = 0: the element step and dampers
  record_sphere_contact();
  dt_ = stable_dt();
  dt_first_ = dt_;
  refresh_energy();
}

StepStatus ExplicitLoop::step() {
  const double dt_old = dt_;
  const double kick = steps_ == 0 ? 0.5 * dt_ : 0.5 * (dt_prev_ + dt_);
  PhaseClock clock(phase_times_);
  kick_particles_and_spheres(kick);
  clock.mark(LoopPhase::kick_particles);
  kick_nodes(kick);
  clock.mark(LoopPhase::kick_nodes);
  if (settling_rate_ > 0) settle_target();
  clock.mark(LoopPhase::settle);
  drift_particles_spheres_nodes();
  time_ += dt_;
  clock.mark(LoopPhase::drift);
  update_neighbours_particles();
  clock.mark(LoopPhase::neighbours);
  compute_forces_particles();
  clock.mark(LoopPhase::particle_forces);
  contact_spheres();
  clock.mark(LoopPhase::contact);
  const StepStatus elements = compute_forces_elements(dt_);
  clock.mark(LoopPhase::element_forces);
  record_sphere_contact();
  refresh_energy();
  clock.mark(LoopPhase::ledger);
  dt_prev_ = dt_old;
  dt_ = stable_dt();
  clock.mark(LoopPhase::stable_dt);
  ++steps_;
  if (!elements.ok) return elements;
  return check_stability();
}

void ExplicitLoop::kick_particles_and_spheres(double k) {
  const sph::ParticleWork w = b_.particles ? b_.particles->kick(k) : sph::ParticleWork{};
  double w_con = w.contact;
  const double half_factor = opt_.half_model ? 0.5 : 1.0;  // sphere forces count the mirror half too
  for (auto& s : spheres_) {
    if (!s.active) continue;
    const double ox = s.vx, oy = s.vy, oz = s.vz;
    s.vx += k * s.fx / s.mass;
    s.vy += k * s.fy / s.mass;
    s.vz += k * s.fz / s.mass;
    w_con += half_factor * k * (s.fx * 0.5 * (ox + s.vx) + s.fy * 0.5 * (oy + s.vy) + s.fz * 0.5 * (oz + s.vz));
    const double owx = s.wx, owy = s.wy, owz = s.wz, inv_i = 1.0 / s.inertia();
    s.wx += k * s.tx * inv_i;
    s.wy += k * s.ty * inv_i;
    s.wz += k * s.tz * inv_i;
    w_con += half_factor * k * (s.tx * 0.5 * (owx + s.wx) + s.ty * 0.5 * (owy + s.wy) + s.tz * 0.5 * (owz + s.wz));
  }
  own_energy_.viscous -= w.viscous;
  own_energy_.artificial_stress -= w.artificial_stress;
  own_energy_.contact -= w_con;
}

void ExplicitLoop::kick_nodes(double k) {
  if (!b_.mesh) return;
  b_.mesh->kick(k, dt_);
  if (b_.tie) {
    const sph::SphBody& sph = *b_.particles;
    b_.tie->follow_nodes(k, b_.particles->particles(), sph.viscous_forces(), sph.artificial_stress_forces(),
                         sph.contact_forces());
  }
}

void ExplicitLoop::settle_target() {
  const double f = std::exp(-settling_rate_ * dt_);
  double ke = b_.particles ? b_.particles->scale_velocities(damped_.data(), f) : 0.0;
  if (b_.mesh && b_.mesh->subcycled()) {  // each level by its own step
    own_energy_.settling += (1.0 - f * f) * ke + b_.mesh->settle(settling_rate_, dt_);
    return;
  }
  if (b_.mesh) {
    ke += b_.mesh->kinetic_energy();
    b_.mesh->scale_velocities(f);  // the tied particles follow at the next kick (scaled alike above)
  }
  own_energy_.settling += (1.0 - f * f) * ke;  // a uniform scaling removes this exactly
}

void ExplicitLoop::drift_particles_spheres_nodes() {
  if (b_.particles) b_.particles->drift(dt_);
  for (auto& s : spheres_)
    if (s.active) {
      s.x += dt_ * s.vx;
      s.y += dt_ * s.vy;
      s.z += dt_ * s.vz;
    }
  if (b_.mesh) b_.mesh->drift(dt_);
}

void ExplicitLoop::update_neighbours_particles() {
  if (b_.particles && b_.particles->update_neighbours()) renumber_particles();
}

void ExplicitLoop::renumber_particles() {
  const sph::SphBody& sph = *b_.particles;
  if (b_.tie) b_.tie->renumber(sph.new_index().data());
  const std::size_t n = sph.particles().n_real;
  if (damped_.size() == n) permute_records(damped_, sph.order().data(), n, 1, scratch8_);
}

void ExplicitLoop::compute_forces_particles() {
  sph::SphBody* sph = b_.particles;
  if (!sph) return;
  sph->compute_velocity_gradient();
  sph->update_material(dt_);
  sph->refresh_ghosts();
  sph->compute_forces();
}

void ExplicitLoop::contact_spheres() {
  reset_sphere_forces(spheres_);
  if (b_.particles)
    contact_spheres_particles(spheres_, b_.particles->particles(), b_.particles->contact_forces(),
                              b_.particles->options().spacing, opt_.contact, dt_, opt_.half_model);
  if (b_.mesh) contact_spheres_nodes(spheres_, *b_.mesh, opt_.contact, dt_, opt_.half_model);
}

StepStatus ExplicitLoop::compute_forces_elements(double dt) {
  StepStatus st;
  if (!b_.mesh) return st;
  if (!b_.mesh->compute_forces(dt, time_)) {
    st.ok = false;
    st.reason = "FE distortion: " + b_.mesh->why();
    return st;
  }
  if (b_.tie) b_.tie->transfer_forces(b_.particles->particles());
  return st;
}

void ExplicitLoop::record_sphere_contact() {
  for (auto& s : spheres_) {
    if (!s.active) continue;
    const double F = std::sqrt(s.fx * s.fx + s.fy * s.fy + s.fz * s.fz);
    if (F > 0.0) {
      if (!s.touched) s.first_contact_time = time_;
      s.touched = true;
      s.in_contact = true;
      s.last_contact_time = time_;
      s.peak_force = std::max(s.peak_force, F);
    } else {
      s.in_contact = false;
    }
    s.max_indentation = std::max(s.max_indentation, -(s.z - s.radius));
  }
}

void ExplicitLoop::refresh_energy() {
  own_energy_.kinetic_target = b_.particles ? b_.particles->kinetic_energy() : 0.0;
  own_energy_.internal = b_.particles ? b_.particles->internal_energy() : 0.0;
  const double half_factor = opt_.half_model ? 0.5 : 1.0;  // a half model holds half of each sphere's energy
  double kes = 0;
  for (const auto& s : spheres_) kes += half_factor * s.kinetic_energy();  // departed spheres keep what they left with
  own_energy_.kinetic_spheres = kes;
  energy_ = own_energy_;
  if (b_.mesh) {
    const fe::FeEnergy& f = b_.mesh->energy();
    const coupling::TiedWork tied = b_.tie ? b_.tie->work() : coupling::TiedWork{};
    energy_.kinetic_target += b_.mesh->kinetic_energy();
    energy_.internal += b_.mesh->internal_energy();
    energy_.hourglass += f.hourglass;
    energy_.viscous += f.viscous + tied.viscous;
    energy_.artificial_stress += tied.artificial_stress;
    energy_.boundary += f.boundary;
    energy_.eroded += f.eroded;
    energy_.contact += tied.contact - f.contact_work;
  }
}

double ExplicitLoop::stable_dt() {
  double dt = b_.particles ? b_.particles->stable_dt() : kNoLimit;
  if (b_.mesh) dt = std::min(dt, b_.mesh->stable_dt());
  return dt;
}

StepStatus ExplicitLoop::check_stability() const {
  StepStatus st;
  const double total = energy_.total();
  if (!std::isfinite(total) || !std::isfinite(dt_)) {
    st.ok = false;
    st.reason = "non-finite state (NaN or Inf in energies or time step)";
    if (b_.particles) st.reason += b_.particles->first_non_finite();
    return st;
  }
  if (energy_.initial > 0 && std::fabs(energy_.balance_error()) > opt_.max_energy_error) {
    st.ok = false;
    st.reason = "energy balance error " + std::to_string(energy_.balance_error()) + " beyond the bound " +
                std::to_string(opt_.max_energy_error);
    return st;
  }
  if (dt_ < opt_.min_dt_ratio * dt_first_) {
    st.ok = false;
    char buf[160];
    std::snprintf(buf, sizeof buf, "time step collapsed to %.3g s (%.3g of the first), set by the %s", dt_,
                  dt_ / dt_first_, b_.mesh && b_.mesh->stable_dt() <= dt_ ? "mesh (a crushed element)" : "particles");
    st.reason = buf;
    return st;
  }
  if (b_.particles) {
    const sph::Particles& p = b_.particles->particles();
    for (std::size_t i = 0; i < p.n_real; ++i)
      if ((p.fixed[i] & sph::kTied) && p.mat.failed[i]) {
        // Past the tie the mesh cannot fail as the particles do (and the crater
        // would run into elements): the SPH zone is too small for this damage.
        st.ok = false;
        char buf[240];
        std::snprintf(buf, sizeof buf,
                      "failure reached the particles tied to the mesh (particle %zu at %.4g %.4g %.4g m): the SPH "
                      "zone is too small for this crater (give a larger zone_half_width_m / zone_depth_m)",
                      i, p.x[i], p.y[i], p.z[i]);
        st.reason = buf;
        return st;
      }
  }
  const std::size_t held_hits =
      (b_.particles ? b_.particles->held_contacts() : 0) + (b_.mesh ? b_.mesh->held_contacts() : 0);
  if (held_hits > 0) {
    st.ok = false;
    st.reason = "a sphere touched the target outside the active region (held particles or nodes): give a larger "
                "active_region_margin";
    return st;
  }
  if (b_.mesh && b_.mesh->subcycle_hits() > 0) {
    st.ok = false;
    st.reason = "a contact or tie force reached a subcycled mesh node between its steps (a sphere touched the "
                "mesh where it is coarse): run with subcycle_levels 0 or a larger SPH zone";
    return st;
  }
  const double vmax =
      opt_.max_speed_m_s > 0 ? opt_.max_speed_m_s : 20.0 * max_sphere_speed_ + model_.wave_speed(model_.rho0);
  const double fastest = b_.particles ? b_.particles->fastest_speed() : 0.0;
  if (fastest > vmax) {
    st.ok = false;
    st.reason = "particle speed " + std::to_string(fastest) + " m/s beyond the bound " + std::to_string(vmax) + " m/s";
  }
  return st;
}

void ExplicitLoop::momentum(double out[3]) const {
  if (b_.particles) b_.particles->momentum(out);
  else out[0] = out[1] = out[2] = 0;
  const double half_factor = opt_.half_model ? 0.5 : 1.0;
  for (const auto& s : spheres_) {
    out[0] += half_factor * s.mass * s.vx;
    out[1] += half_factor * s.mass * s.vy;
    out[2] += half_factor * s.mass * s.vz;
  }
  if (b_.mesh) {
    double m[3];
    b_.mesh->momentum(m);  // lumped masses include the tied particles
    for (int d = 0; d < 3; ++d) out[d] += m[d];
  }
}

void ExplicitLoop::set_settling(double per_s, const std::vector<std::uint8_t>& damped) {
  settling_rate_ = per_s;
  damped_ = damped;
  damped_.resize(b_.particles ? b_.particles->particles().n_real : 0, 0);
}

void ExplicitLoop::set_held(std::vector<std::uint8_t> particles, const std::vector<std::uint8_t>& nodes) {
  double ke = 0;
  if (b_.mesh) ke += b_.mesh->set_held(nodes);
  if (b_.particles) {
    if (b_.tie) b_.tie->hold_with_nodes(particles);
    ke += b_.particles->set_held(particles);
  }
  own_energy_.settling += ke;
  refresh_energy();
}

double ExplicitLoop::settling_kinetic_energy() const {
  const double ke = b_.particles ? b_.particles->kinetic_energy(damped_.data()) : 0.0;
  return ke + (b_.mesh ? b_.mesh->kinetic_energy() : 0.0);
}

double ExplicitLoop::settling_out_of_balance_energy() const {
  const double tau = settling_rate_ > 0 ? 1.0 / settling_rate_ : 0.0;
  const double sum = b_.particles ? b_.particles->mass_acceleration_squared(damped_.data()) : 0.0;
  return 0.5 * tau * tau * sum + (b_.mesh ? b_.mesh->out_of_balance_energy(tau) : 0.0);
}

namespace {
void archive_ledger(StateArchive& a, const std::string& p, EnergyLedger& e) {
  for (auto& [name, v] : {std::pair<const char*, double*>{"kinetic_target", &e.kinetic_target},
                          {"kinetic_spheres", &e.kinetic_spheres}, {"internal", &e.internal},
                          {"contact", &e.contact}, {"viscous", &e.viscous},
                          {"artificial_stress", &e.artificial_stress}, {"hourglass", &e.hourglass},
                          {"boundary", &e.boundary}, {"eroded", &e.eroded}, {"settling", &e.settling},
                          {"initial", &e.initial}})
    a.field(p + name, *v);
}
}  // namespace

void ExplicitLoop::archive(StateArchive& a) {
  a.scope("loop");
  a.field("time", time_);
  a.field("dt", dt_);
  a.field("dt_prev", dt_prev_);
  a.field("dt_first", dt_first_);
  std::int64_t steps = steps_;
  a.field("steps", steps);
  steps_ = static_cast<long>(steps);
  a.field("max_sphere_speed", max_sphere_speed_);
  a.field("settling_rate", settling_rate_);
  a.field("damped", damped_);
  archive_ledger(a, "own_energy_", own_energy_);
  archive_ledger(a, "energy_", energy_);
  // Spheres: one array per member.
  std::size_t n = spheres_.size();
  a.field("spheres", n);
  spheres_.resize(n);
  auto column = [&](const char* name, auto member) {
    std::vector<double> v(n);
    for (std::size_t i = 0; i < n; ++i) v[i] = static_cast<double>(spheres_[i].*member);
    a.field(std::string("sphere_") + name, v);
    for (std::size_t i = 0; i < n; ++i) spheres_[i].*member = static_cast<std::remove_reference_t<decltype(spheres_[i].*member)>>(v.at(i));
  };
  column("x", &RigidSphere::x), column("y", &RigidSphere::y), column("z", &RigidSphere::z);
  column("vx", &RigidSphere::vx), column("vy", &RigidSphere::vy), column("vz", &RigidSphere::vz);
  column("wx", &RigidSphere::wx), column("wy", &RigidSphere::wy), column("wz", &RigidSphere::wz);
  column("radius", &RigidSphere::radius), column("mass", &RigidSphere::mass);
  column("fx", &RigidSphere::fx), column("fy", &RigidSphere::fy), column("fz", &RigidSphere::fz);
  column("tx", &RigidSphere::tx), column("ty", &RigidSphere::ty), column("tz", &RigidSphere::tz);
  column("active", &RigidSphere::active), column("in_contact", &RigidSphere::in_contact);
  column("touched", &RigidSphere::touched), column("first_contact_time", &RigidSphere::first_contact_time);
  column("last_contact_time", &RigidSphere::last_contact_time), column("peak_force", &RigidSphere::peak_force);
  column("max_indentation", &RigidSphere::max_indentation);
  a.scope("");
  if (b_.particles) b_.particles->archive(a);
  if (b_.mesh) b_.mesh->archive(a);
  if (b_.tie) b_.tie->archive(a);
}

}  // namespace erosion
