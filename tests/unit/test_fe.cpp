// Hex8 finite-element verification: patch test, wave speed, absorbing faces.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <vector>

#include "core/state_archive.hpp"
#include "fe/fe_body.hpp"
#include "fe/hex8_kernel.hpp"
#include "sweeps/material_json.hpp"
#include "elastic_ti64.hpp"

using namespace erosion;
using namespace erosion::fe;

namespace {

// A column of elements along z: [-w, w] x [0, w] x [-length, 0], size e.
HexMesh column(double e, int cells, bool absorbing_bottom) {
  GradedBlockSpec s;
  s.half_width = s.fine_half_width = 0.5 * e;
  s.depth = s.fine_depth = cells * e;
  s.fine_size = e;
  s.growth = 1.0;
  s.half_model = true;
  s.absorbing_sides = false;
  s.absorbing_bottom = absorbing_bottom;
  return build_graded_block(s);
}

// A full (not half) block of uniform elements of size e, `across` elements
// wide in x and y and `deep` elements deep, all faces damped.
HexMesh uniform_block(double e, int across, int deep) {
  GradedBlockSpec s;
  s.half_width = s.fine_half_width = 0.5 * across * e;
  s.depth = s.fine_depth = deep * e;
  s.fine_size = e;
  s.growth = 1.0;
  s.half_model = false;
  return build_graded_block(s);
}

// Central-difference loop over an FE body; `drive(t)` prescribes what it must
// after each kick, `observe(t)` reads the state after each step.
template <class Drive, class Observe>
void run(FeBody& b, double t_end, Drive drive, Observe observe) {
  double t = 0, dt = b.stable_dt(), dt_prev = dt;
  b.compute_forces(0.0, 0.0);
  bool first = true;
  while (t < t_end) {
    b.kick(first ? 0.5 * dt : 0.5 * (dt_prev + dt));
    first = false;
    drive(t + 0.5 * dt);
    b.drift(dt);
    t += dt;
    REQUIRE(b.compute_forces(dt, t));
    observe(t);
    dt_prev = dt;
    dt = b.stable_dt();
  }
}

}  // namespace

TEST_CASE("Patch test: a linear velocity field gives the same strain in every element of a distorted mesh",
          "[verification][fe]") {
  const MaterialModel m = elastic_ti64();
  GradedBlockSpec s;
  s.half_width = 4e-4;
  s.depth = 4e-4;
  s.fine_half_width = 1e-4;
  s.fine_depth = 1e-4;
  s.fine_size = 2.5e-5;
  s.growth = 1.4;
  s.half_model = false;
  HexMesh mesh = build_graded_block(s);
  // Distort the interior nodes randomly by up to 20 % of the fine size.
  std::uint64_t state = 11;
  auto rnd = [&] { state = state * 6364136223846793005ULL + 1442695040888963407ULL; return ((state >> 33) % 2001) / 1000.0 - 1.0; };
  for (std::size_t a = 0; a < mesh.nodes(); ++a) {
    const bool outer = std::fabs(std::fabs(mesh.x[a]) - 4e-4) < 1e-12 || std::fabs(std::fabs(mesh.y[a]) - 4e-4) < 1e-12 ||
                       std::fabs(mesh.z[a] + 4e-4) < 1e-12 || mesh.z[a] == 0.0;
    const double dx = rnd(), dy = rnd(), dz = rnd();
    if (outer) continue;
    mesh.x[a] += 0.2 * 2.5e-5 * dx;
    mesh.y[a] += 0.2 * 2.5e-5 * dy;
    mesh.z[a] += 0.2 * 2.5e-5 * dz;
  }
  FeOptions o;
  o.dampers = false;
  FeBody b(m, o, mesh);
  const double G[9] = {10, -3, 2, 4, -7, 1, 0.5, 6, 3};  // 1/s
  for (std::size_t a = 0; a < b.nodes(); ++a) {
    b.vx[a] = G[0] * b.x[a] + G[1] * b.y[a] + G[2] * b.z[a];
    b.vy[a] = G[3] * b.x[a] + G[4] * b.y[a] + G[5] * b.z[a];
    b.vz[a] = G[6] * b.x[a] + G[7] * b.y[a] + G[8] * b.z[a];
  }
  REQUIRE(b.compute_forces(1e-6, 0.0));  // strain 1e-5: stress far above the round-off of rho = m / V
  double lo = 1e300, hi = -1e300;
  for (std::size_t e = 0; e < b.elements(); ++e)
    for (double v : {b.mat.sxx[e], b.mat.syy[e], b.mat.sxy[e], b.mat.szx[e], b.mat.pressure[e]}) {
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  // Every element sees the same strain increment: the stresses agree to round-off.
  double spread = 0;
  for (std::size_t e = 1; e < b.elements(); ++e)
    spread = std::max({spread, std::fabs(b.mat.sxx[e] - b.mat.sxx[0]), std::fabs(b.mat.sxy[e] - b.mat.sxy[0]),
                       std::fabs(b.mat.pressure[e] - b.mat.pressure[0])});
  const double scale = std::max(std::fabs(lo), std::fabs(hi));
  INFO("stress scale " << scale << " Pa, spread " << spread << " Pa");
  REQUIRE(scale > 0);
  CHECK(spread < 1e-9 * scale);
}

TEST_CASE("Patch test: a uniform stress gives no force at interior nodes of a distorted mesh", "[verification][fe]") {
  // Sum over elements of dV/dx_a is the derivative of the total volume: zero
  // for an interior node, whatever the shapes.
  std::uint64_t state = 5;
  auto rnd = [&] { state = state * 6364136223846793005ULL + 1442695040888963407ULL; return ((state >> 33) % 2001) / 1000.0 - 1.0; };
  GradedBlockSpec s;
  s.half_width = s.fine_half_width = 1e-4;
  s.depth = s.fine_depth = 2e-4;
  s.fine_size = 2.5e-5;
  s.half_model = false;
  HexMesh mesh = build_graded_block(s);
  for (std::size_t a = 0; a < mesh.nodes(); ++a) {
    mesh.x[a] += 5e-6 * rnd();
    mesh.y[a] += 5e-6 * rnd();
    mesh.z[a] += 5e-6 * rnd();
  }
  std::vector<double> gsum(3 * mesh.nodes(), 0.0);
  double total = 0;
  for (std::size_t e = 0; e < mesh.elements(); ++e) {
    double x[8], y[8], z[8], gx[8], gy[8], gz[8];
    for (int a = 0; a < 8; ++a) {
      const int k = mesh.conn[8 * e + a];
      x[a] = mesh.x[k]; y[a] = mesh.y[k]; z[a] = mesh.z[k];
    }
    total += hex_volume_gradient(x, y, z, gx, gy, gz);
    for (int a = 0; a < 8; ++a) {
      const int k = mesh.conn[8 * e + a];
      gsum[3 * k] += gx[a]; gsum[3 * k + 1] += gy[a]; gsum[3 * k + 2] += gz[a];
    }
  }
  // The volumes of the distorted elements fill the distorted block exactly.
  double worst = 0;
  std::size_t interior = 0;
  for (std::size_t a = 0; a < mesh.nodes(); ++a) {
    int count = 0;
    for (std::int32_t k : mesh.conn) count += k == static_cast<std::int32_t>(a);
    if (count < 8) continue;
    ++interior;
    for (int d = 0; d < 3; ++d) worst = std::max(worst, std::fabs(gsum[3 * a + d]));
  }
  const double face = 2.5e-5 * 2.5e-5;  // one element's dV/dx is ~ a face area
  REQUIRE(interior > 50);
  CHECK(worst < 1e-12 * face);
  CHECK(total > 0);
}

namespace {

// The closed-form speeds (VERIFICATION.md) from the material file's own
// constants, not through the engine's MaterialModel, so that a constant the
// engine misreads moves the measured speed away from the reference:
// c_p = sqrt((rho0 C0^2 + 4G/3) / rho0) (EOS bulk modulus), c_s = sqrt(G / rho0).
struct ClosedFormSpeeds {
  double p, s;
};
ClosedFormSpeeds closed_form_speeds() {
  const MaterialData d = load_material_file(std::string(EROSION_SOURCE_DIR) + "/cases/materials/ti6al4v-elastic.json");
  const double rho = d.density_kg_m3, K = rho * d.eos.C0_m_s * d.eos.C0_m_s, G = d.elastic.shear_modulus_pa;
  return {std::sqrt((K + 4.0 * G / 3.0) / rho), std::sqrt(G / rho)};
}

// A column 80 elements of 10 um long in 1-D strain (P: only z free; S: only
// x free), driven at the top with a velocity ramped to 1 m/s over 10
// elements of travel. The speed between stations 20 and 60 elements down,
// from the times the station's velocity first reaches half the drive.
double measured_wave_speed(bool shear) {
  const MaterialModel m = elastic_ti64();
  const double e = 1e-5;
  const int cells = 80;
  FeOptions o;
  FeBody b(m, o, column(e, cells, false));
  const std::uint8_t free_axis = shear ? kNodeFixX : kNodeFixZ;
  for (std::size_t a = 0; a < b.nodes(); ++a) b.fixed[a] = (kNodeFixX | kNodeFixY | kNodeFixZ) & ~free_axis;
  const ClosedFormSpeeds cf = closed_form_speeds();
  const double c = shear ? cf.s : cf.p, v0 = 1.0, ramp = 10 * e / c;
  std::vector<std::size_t> top;
  for (std::size_t a = 0; a < b.nodes(); ++a)
    if (b.z[a] == 0.0) { top.push_back(a); b.fixed[a] = kNodeFixX | kNodeFixY | kNodeFixZ; }
  const double stations[2] = {-20 * e, -60 * e};
  std::vector<std::size_t> members[2];
  for (int k = 0; k < 2; ++k)
    for (std::size_t a = 0; a < b.nodes(); ++a)
      if (std::fabs(b.z[a] - stations[k]) < 0.1 * e) members[k].push_back(a);
  std::vector<double> times, speed[2];
  auto velocity = [&](std::size_t a) { return shear ? b.vx[a] : b.vz[a]; };
  run(b, 75 * e / c,
      [&](double t) {
        for (std::size_t a : top) (shear ? b.vx[a] : b.vz[a]) = -v0 * std::min(1.0, t / ramp);
      },
      [&](double t) {
        times.push_back(t);
        for (int k = 0; k < 2; ++k) {
          double sum = 0;
          for (std::size_t a : members[k]) sum += -velocity(a);
          speed[k].push_back(sum / members[k].size());
        }
      });
  double arrival[2];
  for (int k = 0; k < 2; ++k) {
    arrival[k] = -1;
    for (std::size_t q = 1; q < times.size() && arrival[k] < 0; ++q)
      if (speed[k][q] >= 0.5 * v0)
        arrival[k] = times[q - 1] + (0.5 * v0 - speed[k][q - 1]) / (speed[k][q] - speed[k][q - 1]) * (times[q] - times[q - 1]);
    REQUIRE(arrival[k] > 0);
  }
  return (stations[0] - stations[1]) / (arrival[1] - arrival[0]);
}

}  // namespace

TEST_CASE("Elastic P and S waves travel along an FE column at c_p within 0.6 % and c_s within 0.9 %",
          "[verification][fe]") {
  // The reference speeds are VERIFICATION.md's (6240 and 3076 m/s for the
  // reference study's Table 1). Measured: P -0.28 %, S -0.44 % (the
  // dispersion of 10 elements of ramp); tolerances about twice that. A 5 %
  // error of G moves c_s by 2.5 %, of C0 moves c_p by 3.4 %.
  const ClosedFormSpeeds cf = closed_form_speeds();
  REQUIRE(cf.p == Approx(6240).epsilon(0.001));
  REQUIRE(cf.s == Approx(3076).epsilon(0.001));
  const double p = measured_wave_speed(false), s = measured_wave_speed(true);
  INFO("P " << p << " m/s against " << cf.p << " (" << 100 * (p / cf.p - 1) << " %); S " << s << " m/s against "
            << cf.s << " (" << 100 * (s / cf.s - 1) << " %)");
  CHECK(p == Approx(cf.p).epsilon(0.006));
  CHECK(s == Approx(cf.s).epsilon(0.009));
}

namespace {

// A sin^2 velocity pulse (P: along the column, S: across it) driven in at the
// top of a column; returns the column's energy after the pulse has met the
// bottom face over the energy it held on the way down.
double reflected_energy_fraction(bool shear, bool absorbing) {
  const MaterialModel m = elastic_ti64();
  const double e = 1e-5;
  const int cells = 120;
  FeOptions o;
  o.bulk_q1 = o.bulk_q2 = 0;  // no shock here: the pulse's energy stays in the column unless the face takes it
  FeBody b(m, o, column(e, cells, absorbing));
  const std::uint8_t free_axis = shear ? kNodeFixX : kNodeFixZ;
  for (std::size_t a = 0; a < b.nodes(); ++a) b.fixed[a] = (kNodeFixX | kNodeFixY | kNodeFixZ) & ~free_axis;
  std::vector<std::size_t> top;
  for (std::size_t a = 0; a < b.nodes(); ++a)
    if (b.z[a] == 0.0) { top.push_back(a); b.fixed[a] = kNodeFixX | kNodeFixY | kNodeFixZ; }
  const double c = shear ? std::sqrt(m.G / m.rho0) : m.wave_speed(m.rho0);
  const double duration = 20 * e / c, travel = cells * e / c;
  double e_in = 0, e_out = 0;
  run(b, 2.2 * travel,
      [&](double t) {
        const double s = t < duration ? std::sin(M_PI * t / duration) : 0.0;
        for (std::size_t a : top) (shear ? b.vx[a] : b.vz[a]) = -1.0 * s * s;
      },
      [&](double t) {
        const double energy = b.kinetic_energy() + b.internal_energy();
        if (t < 0.6 * travel) e_in = energy;  // the pulse is wholly inside, before the bottom
        e_out = energy;                       // last: long after it met the bottom, before it is back at the top
      });
  return e_out / e_in;
}

}  // namespace

TEST_CASE("Absorbing face: plane P and S pulses reflect less than 5 % of their energy", "[verification][fe]") {
  const double p_damped = reflected_energy_fraction(false, true), p_free = reflected_energy_fraction(false, false);
  const double s_damped = reflected_energy_fraction(true, true), s_free = reflected_energy_fraction(true, false);
  INFO("P: damped " << p_damped << ", free " << p_free << "; S: damped " << s_damped << ", free " << s_free);
  CHECK(p_damped < 0.05);
  CHECK(s_damped < 0.05);
  CHECK(p_free > 0.9);  // a free (undamped) face gives it back
  CHECK(s_free > 0.9);
}

TEST_CASE("Viscous hourglass control resists an hourglass mode with 0.25 Q_hg rho c V^(2/3) gamma (gamma . v)",
          "[verification][fe]") {
  // One cube of side h whose nodes move in x with v0 times an hourglass base
  // vector Gamma (Flanagan & Belytschko 1981): no strain rate, so no stress
  // and no bulk viscosity, only the hourglass force. On a cube gamma = Gamma
  // (|Gamma_a| = 1), so q = sum_a gamma_a v_a = 8 v0, the force on each node
  // is -0.25 Q_hg rho c h^2 q Gamma_a, and the step dissipates
  // 0.25 Q_hg rho c h^2 q^2 dt = 16 Q_hg rho c h^2 v0^2 dt. c is the closed-form
  // c_p of the material data, Q_hg the spec's coefficient.
  const MaterialModel m = elastic_ti64();
  const double h = 2e-5, v0 = 0.3;
  FeOptions o;
  o.dampers = false;
  o.hourglass = 0.1;
  FeBody b(m, o, uniform_block(h, 1, 1));
  REQUIRE(b.elements() == 1);
  for (int mode = 0; mode < 4; ++mode) {
    for (int a = 0; a < 8; ++a) b.vx[b.mesh().conn[a]] = v0 * kHourglassBase[mode][a];
    const double before = b.energy().hourglass, dt = 1e-10;
    REQUIRE(b.compute_forces(dt, 0.0));
    const double rho = 4428.0, c = closed_form_speeds().p;
    const double expected = 16 * o.hourglass * rho * c * h * h * v0 * v0 * dt;
    INFO("mode " << mode);
    CHECK(b.energy().hourglass - before == Approx(expected).epsilon(1e-9));
    // The force on each node: |F| = 2 Q_hg rho c h^2 v0 along x; sum F^2 / m = 8 F^2 / (rho h^3 / 8).
    const double F = 2 * o.hourglass * rho * c * h * h * v0, tau = 1e-8;
    CHECK(b.out_of_balance_energy(tau) == Approx(0.5 * tau * tau * 64 * F * F / (rho * h * h * h)).epsilon(1e-9));
  }
}

TEST_CASE("Stiffness hourglass control: one step of an hourglass mode gives the force eps M h v0 dt / 2 and keeps it",
          "[verification][fe]") {
  // The cube of the viscous test, its nodes moving in x with v0 Gamma_a for
  // one step dt. Stiffness form: dQ = dt (k / 8) q with k = eps M sum_a
  // |dV/dx_a|^2 / (3V); on a cube |dV/dx_a|^2 = 3 h^4 / 16, so k = eps M h / 2
  // and, with q = 8 v0, each node gets |F| = eps M h v0 dt / 2 along x. The
  // force stays when the nodes stop (it is a spring, not a dashpot). M = the
  // closed-form rho c_p^2 of the material data, eps the spec's coefficient.
  const MaterialModel m = elastic_ti64();
  const double h = 2e-5, v0 = 0.3, dt = 1e-10, tau = 1e-8, rho = 4428.0;
  const double M = rho * closed_form_speeds().p * closed_form_speeds().p;
  FeOptions o;
  o.dampers = false;
  o.hourglass_form = HourglassForm::stiffness;
  o.hourglass = 0.05;
  for (int mode = 0; mode < 4; ++mode) {
    FeBody b(m, o, uniform_block(h, 1, 1));
    REQUIRE(b.elements() == 1);
    for (int a = 0; a < 8; ++a) b.vx[b.mesh().conn[a]] = v0 * kHourglassBase[mode][a];
    REQUIRE(b.compute_forces(dt, 0.0));
    const double F = 0.5 * o.hourglass * M * h * v0 * dt;
    const double oob = 0.5 * tau * tau * 8 * F * F / (rho * h * h * h / 8);  // sum F^2 / 2m over 8 nodes
    INFO("mode " << mode);
    CHECK(b.out_of_balance_energy(tau) == Approx(oob).epsilon(1e-9));
    CHECK(b.energy().hourglass == Approx(0.5 * F * 8 * v0 * dt).epsilon(1e-9));  // (0 + Q) / 2 q dt: k du^2 / 2 stored
    for (int a = 0; a < 8; ++a) b.vx[b.mesh().conn[a]] = 0.0;
    REQUIRE(b.compute_forces(0.0, 0.0));  // at rest, no time: the force is still there
    CHECK(b.out_of_balance_energy(tau) == Approx(oob).epsilon(1e-9));
  }
}

TEST_CASE("Stiffness hourglass control: a free cube's hourglass mode swings at omega = 2 c_p sqrt(eps) / h and keeps "
          "its energy",
          "[verification][fe]") {
  // Node stiffness k = eps M h / 2 (the test above) over the node mass
  // rho h^3 / 8: omega^2 = 4 eps c_p^2 / h^2. The central-difference loop
  // swings at (2 / dt) asin(omega dt / 2): that is the closed form compared.
  // Nothing dissipates (no strain rate at the centre, no bulk viscosity), so
  // the kinetic energy comes back each half period and kinetic + hourglass
  // work stays at the start's kinetic energy.
  const MaterialModel m = elastic_ti64();
  const double h = 2e-5, v0 = 0.3, c = closed_form_speeds().p;
  for (double eps : {0.05, 0.1}) {
    FeOptions o;
    o.dampers = false;
    o.hourglass_form = HourglassForm::stiffness;
    o.hourglass = eps;
    FeBody b(m, o, uniform_block(h, 1, 1));
    const int mode = 1;
    for (int a = 0; a < 8; ++a) b.vx[b.mesh().conn[a]] = v0 * kHourglassBase[mode][a];
    const double ke0 = b.kinetic_energy(), dt = 0.1 * b.stable_dt();
    const double omega = 2 * c * std::sqrt(eps) / h, omega_h = 2 / dt * std::asin(0.5 * omega * dt);
    std::vector<double> crossings;
    double t_prev = 0, amp_prev = 0, worst_ke = 0, worst_balance = 0, peak_work = 0;
    auto amplitude = [&] {  // the mode's displacement in x
      double s = 0;
      for (int a = 0; a < 8; ++a) {
        const std::int32_t k = b.mesh().conn[a];
        s += kHourglassBase[mode][a] * (b.x[k] - b.mesh().x[k]);
      }
      return s / 8;
    };
    // A fixed step a tenth of the stable one: the leapfrog's half-step
    // velocities then differ from the continuous swing's by (omega dt)^2 / 4
    // = 2e-4 (at the stable step 2-4 %, and the bulk viscosity's share,
    // shortening the steps of the compressed half of each swing, pumps it).
    double t = 0;
    b.compute_forces(0.0, 0.0);
    b.kick(0.5 * dt);
    while (t < 10 * 2 * M_PI / omega) {
      b.drift(dt);
      t += dt;
      REQUIRE(b.compute_forces(dt, t));
      b.kick(dt);
      const double amp = amplitude();
      if (amp_prev > 0 && amp <= 0) crossings.push_back(t - (t - t_prev) * amp / (amp - amp_prev));
      amp_prev = amp;
      t_prev = t;
      const double ke = b.kinetic_energy(), work = b.energy().hourglass;
      worst_balance = std::max(worst_balance, std::fabs(ke + work - ke0) / ke0);
      peak_work = std::max(peak_work, work / ke0);
      if (t > 9 * 2 * M_PI / omega) worst_ke = std::max(worst_ke, ke / ke0);  // in the last period
    }
    REQUIRE(crossings.size() >= 8);
    const double period = (crossings.back() - crossings.front()) / (crossings.size() - 1);
    INFO("eps " << eps << ": period " << period << " s against " << 2 * M_PI / omega_h << " (continuous "
                << 2 * M_PI / omega << "), dt " << dt << ", |kinetic + hourglass work - start| / start up to "
                << worst_balance << ", hourglass work's peak " << peak_work << ", kinetic energy in the last period "
                << worst_ke);
    CHECK(period == Approx(2 * M_PI / omega_h).epsilon(0.002));
    // Measured: the work's peak and the last period's kinetic energy 1.0002 /
    // 1.0003 of the start; kinetic + work 1.4 / 1.9 % off at worst, the half
    // step between the two (omega dt = 2.7 / 3.8 %). Tolerances 0.2 %.
    CHECK(peak_work == Approx(1.0).epsilon(0.002));  // all the energy is stored at the turning points
    CHECK(worst_ke == Approx(1.0).epsilon(0.002));   // and given back, ten periods on
    CHECK(worst_balance < 0.03);
  }
}

TEST_CASE("Stiffness hourglass control: a body restored from its archive continues with the same bits", "[fe]") {
  // The stored hourglass forces are state: a checkpoint without them would
  // restart every element's hourglass spring from zero. A plastic shear of a
  // free 5 x 5 x 5 block with the stiffness form, archived after 200 steps.
  const MaterialModel model =
      MaterialModel::from(load_material_file(std::string(EROSION_SOURCE_DIR) + "/cases/materials/ti6al4v.json"));
  const double e = 10e-6;
  FeOptions o;
  o.dampers = false;
  o.hourglass_form = HourglassForm::stiffness;
  auto start = [&] {
    FeBody b(model, o, uniform_block(e, 5, 5));
    for (std::size_t a = 0; a < b.nodes(); ++a) {
      b.vx[a] = 250 * std::sin(M_PI * b.z[a] / (5 * e)) + 40 * std::sin(7 * a);  // shear and some hourglass noise
      b.vz[a] = -150 * std::sin(M_PI * b.x[a] / (5 * e));
    }
    return b;
  };
  FeBody whole = start();
  const double dt = 0.5 * whole.stable_dt();
  auto steps = [&](FeBody& b, int n) {
    for (int i = 0; i < n; ++i) {
      b.drift(dt);
      REQUIRE(b.compute_forces(dt, 0.0));
      b.kick(dt);
    }
  };
  whole.compute_forces(0.0, 0.0);
  whole.kick(0.5 * dt);
  steps(whole, 200);
  StateArchive saved(StateArchive::Mode::save);
  whole.archive(saved);
  steps(whole, 200);
  FeBody resumed = start();
  StateArchive load(StateArchive::Mode::load);
  load.f64 = saved.f64;
  load.u8 = saved.u8;
  load.i32 = saved.i32;
  load.i64 = saved.i64;
  resumed.archive(load);
  steps(resumed, 200);
  CHECK(whole.energy().hourglass > 0);
  CHECK(resumed.x == whole.x);
  CHECK(resumed.vx == whole.vx);
  CHECK(resumed.energy().hourglass == whole.energy().hourglass);
}

TEST_CASE("Out-of-balance energy of a body at rest is (F tau)^2 / 2m over the free components", "[fe][settling]") {
  FeBody b(elastic_ti64(), FeOptions{}, column(10e-6, 4, false));
  b.compute_forces(0.0, 0.0);  // undeformed and at rest: no internal or damper force
  REQUIRE(b.out_of_balance_energy(1e-7) < 1e-30);
  const double tau = 1e-7, F = 0.3;  // N
  const std::size_t free_node = 0, held_node = 1;
  b.fixed[held_node] = kNodeFixZ;
  b.fext_z[free_node] = F;
  b.fext_x[held_node] = F;  // held in z only: x counts
  b.fext_z[held_node] = F;  // does not
  const double expected = 0.5 * tau * tau * F * F * (1.0 / b.mass[free_node] + 1.0 / b.mass[held_node]);
  CHECK(b.out_of_balance_energy(tau) == Approx(expected).epsilon(1e-12));
}

TEST_CASE("Dampers on every face of a uniform block only take energy out, also at its corners", "[fe]") {
  // Uniform elements up to the corners of the damped faces: there an explicit
  // damper is the stiffest thing in the mesh (c dt / m = 2.4 at the element
  // step), and it rang up to 1e22 m/s before the step respected it.
  const double e = 10e-6;
  FeBody b(elastic_ti64(), FeOptions{}, uniform_block(e, 6, 6));
  for (std::size_t a = 0; a < b.nodes(); ++a) {  // a smooth shear and compression
    b.vx[a] = 0.5 * std::sin(M_PI * b.z[a] / (6 * e));
    b.vz[a] = 0.3 * std::cos(M_PI * b.x[a] / (6 * e));
  }
  const double e0 = b.kinetic_energy();
  double worst = 0;
  run(b, 400 * b.stable_dt(), [](double) {},
      [&](double) { worst = std::max(worst, b.kinetic_energy() + b.internal_energy()); });
  const FeEnergy& w = b.energy();
  const double left = b.kinetic_energy() + b.internal_energy();
  INFO("initial " << e0 << " J, largest " << worst << ", left " << left << ", absorbed " << w.boundary);
  CHECK(worst <= e0 * (1 + 1e-3));  // dampers, hourglass and bulk viscosity only dissipate
  CHECK(left < 0.2 * e0);           // most of it gone through the faces
  CHECK(left + w.boundary + w.hourglass + w.viscous == Approx(e0).epsilon(0.02));  // and booked
}

TEST_CASE("The four-lane AVX2 and eight-lane AVX-512 element loops give the same bits as the portable two-lane loop",
          "[fe]") {
  // Lanes do per element exactly the scalar operations (no FMA in any), so
  // the wider loops are a speed-up only. 7 x 7 x 7 = 343 elements: the last
  // block of four has three elements, of eight seven. A plastic shear (largest strain 0.12).
  if (!__builtin_cpu_supports("avx2")) WARN("no AVX2 on this processor: the runs take the portable loop");
  if (!__builtin_cpu_supports("avx512f")) WARN("no AVX-512 on this processor: the widest run takes four lanes or two");
  const MaterialModel model =
      MaterialModel::from(load_material_file(std::string(EROSION_SOURCE_DIR) + "/cases/materials/ti6al4v.json"));
  const double e = 10e-6;
  auto simulate = [&](int lanes) {
    FeOptions o;
    o.element_lanes = lanes;
    o.dampers = false;  // free faces: the shear stays in the block
    FeBody b(model, o, uniform_block(e, 7, 7));
    REQUIRE(b.elements() == 343);
    for (std::size_t a = 0; a < b.nodes(); ++a) {
      b.vx[a] = 250 * std::sin(M_PI * b.z[a] / (7 * e));
      b.vz[a] = -150 * std::sin(M_PI * b.x[a] / (7 * e));
    }
    run(b, 600 * b.stable_dt(), [](double) {}, [](double) {});
    return b;
  };
  const FeBody two = simulate(2);
  double peak_strain = 0;
  for (double p : two.mat.plastic_strain) peak_strain = std::max(peak_strain, p);
  INFO("largest plastic strain " << peak_strain);
  CHECK(peak_strain > 0.05);  // the shear did yield the block
  for (int lanes : {4, 0}) {
    const FeBody wide = simulate(lanes);
    INFO("lanes option " << lanes);
    CHECK(two.x == wide.x);
    CHECK(two.vx == wide.vx);
    CHECK(two.vz == wide.vz);
    CHECK(two.mat.plastic_strain == wide.mat.plastic_strain);
    CHECK(two.mat.damage == wide.mat.damage);
    CHECK(two.mat.sxy == wide.mat.sxy);
    CHECK(two.energy().hourglass == wide.energy().hourglass);
    CHECK(two.stable_dt() == wide.stable_dt());
  }
}
