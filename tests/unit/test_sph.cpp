// SPH kernel verification: linear fields, momentum, symmetry, wave speed, shock, tension.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <vector>

#include "sweeps/material_json.hpp"
#include "sph/lattice.hpp"
#include "sph_target.hpp"

using namespace erosion;
using namespace erosion::sph;
using erosion::testing::SphTarget;
using erosion::testing::steel_sphere;

namespace {

MaterialModel elastic_ti64() {
  MaterialData m = load_material_file(std::string(EROSION_SOURCE_DIR) + "/cases/materials/ti6al4v-elastic.json");
  MaterialModel model = MaterialModel::from(m);
  model.failure = false;
  return model;
}

}  // namespace

TEST_CASE("Corrected velocity gradient is exact for a linear field, also at free surfaces", "[verification][sph]") {
  const MaterialModel m = elastic_ti64();
  SphOptions o;
  o.spacing = 1e-5;
  o.av_alpha = o.av_beta = 0;  // viscosity would act on the first step and bend the field
  SphTarget s(m, o);
  fill_box(s.particles(), m, o.spacing, {0, 8e-5, 0, 8e-5, -8e-5, 0});
  Particles& p = s.particles();
  const double G[9] = {10, -3, 2, 4, -7, 1, 0.5, 6, 3};  // 1/s
  for (std::size_t i = 0; i < p.n_real; ++i) {
    p.vx[i] = G[0] * p.x[i] + G[1] * p.y[i] + G[2] * p.z[i];
    p.vy[i] = G[3] * p.x[i] + G[4] * p.y[i] + G[5] * p.z[i];
    p.vz[i] = G[6] * p.x[i] + G[7] * p.y[i] + G[8] * p.z[i];
  }
  s.initialize();  // zero stress: no forces, so the first step keeps the field
  s.step();
  double worst = 0;
  for (std::size_t i = 0; i < p.n_real; ++i)
    for (int k = 0; k < 9; ++k) worst = std::max(worst, std::fabs(p.L[9 * i + k] - G[k]));
  CHECK(worst < 1e-8 * 10.0);  // round-off relative to |G| ~ 10 1/s
}

TEST_CASE("Total momentum of particles and sphere is conserved to round-off", "[verification][sph]") {
  const MaterialModel m = MaterialModel::from(load_material_file(std::string(EROSION_SOURCE_DIR) + "/cases/materials/ti6al4v.json"));
  SphOptions o;
  o.spacing = 1e-5;
  SphTarget s(m, o);
  fill_box(s.particles(), m, o.spacing, {-1e-4, 1e-4, -1e-4, 1e-4, -1e-4, 0});
  const RigidSphere b = steel_sphere(40, -100);
  s.add_sphere(b);
  s.initialize();
  double p0[3];
  s.total_momentum(p0);
  const double scale = b.mass * 108.0;
  for (int k = 0; k < 400; ++k) REQUIRE(s.step().ok);
  REQUIRE(s.spheres()[0].touched);
  double p1[3];
  s.total_momentum(p1);
  for (int d = 0; d < 3; ++d) {
    INFO("component " << d << ": " << p0[d] << " -> " << p1[d]);
    CHECK(std::fabs(p1[d] - p0[d]) < 1e-10 * scale);
  }
}

TEST_CASE("Half model with mirror ghosts matches the full model within 2 %", "[verification][sph]") {
  const MaterialModel m = elastic_ti64();
  auto run = [&](bool half) {
    SphOptions o;
    o.spacing = 1.3e-5;
    o.symmetry_y = half;
    o.artificial_stress = 0;
    SphTarget s(m, o);
    const double w = 1.3e-4;
    fill_box(s.particles(), m, o.spacing, {-w, w, half ? 0.0 : -w, w, -w, 0}, -w + 2 * o.spacing);
    RigidSphere b;
    b.radius = 2.5e-4;
    b.mass = 7890 * 4.0 / 3.0 * M_PI * std::pow(2.5e-4, 3);
    b.z = b.radius + 1e-7;
    b.vz = -20;
    s.add_sphere(b);
    s.initialize();
    while (!(s.spheres()[0].touched && !s.spheres()[0].in_contact)) REQUIRE(s.step().ok);
    return std::make_pair(s.spheres()[0].peak_force, s.spheres()[0].max_indentation);
  };
  const auto half = run(true), full = run(false);
  CHECK(half.first == Approx(full.first).epsilon(0.02));
  CHECK(half.second == Approx(full.second).epsilon(0.02));
}

TEST_CASE("Elastic wave travels at the longitudinal speed within 3 %", "[verification][sph]") {
  // A piston (the first three layers, velocity ramped to v0 over 10 spacings
  // of travel) drives a compression wave into a slab 20 spacings wide and
  // tall (half model). Near the axis the arrival is 1-D strain until the
  // lateral release arrives, after the half-amplitude point:
  // c_L = sqrt((rho0 C0^2 + 4G/3) / rho0) = 6240 m/s. Arrival = when a
  // station's velocity first reaches half of its own maximum.
  const MaterialModel m = elastic_ti64();
  SphOptions o;
  o.spacing = 1e-5;
  o.symmetry_y = true;
  o.artificial_stress = 0;
  SphTarget s(m, o);
  const double d = o.spacing;
  fill_box(s.particles(), m, d, {0, 60 * d, 0, 10 * d, -10 * d, 10 * d});
  Particles& p = s.particles();
  const double v0 = 1.0;
  for (std::size_t i = 0; i < p.n_real; ++i)
    if (p.x[i] < 3 * d) p.fixed[i] = kFixAll;
  s.initialize();
  const double c_theory = m.wave_speed(m.rho0);
  REQUIRE(c_theory == Approx(6240).epsilon(0.002));
  const double stations[3] = {15.5 * d, 30.5 * d, 45.5 * d};
  // Members by creation position, found every step: the solver reorders its particles by cell.
  auto member = [&](int k, std::size_t i) {
    return std::fabs(p.x0[i] - stations[k]) < 0.1 * d && p.y0[i] < 3 * d && std::fabs(p.z0[i]) < 3 * d;
  };
  std::vector<double> times, speed[3];
  const double ramp = 10 * d / c_theory;
  while (s.time() < 75 * d / c_theory) {
    const double vp = v0 * std::min(1.0, (s.time() + 0.5 * s.dt()) / ramp);
    for (std::size_t i = 0; i < p.n_real; ++i)
      if (p.fixed[i]) p.vx[i] = vp;
    REQUIRE(s.step().ok);
    times.push_back(s.time());
    for (int k = 0; k < 3; ++k) {
      double sum = 0;
      int count = 0;
      for (std::size_t i = 0; i < p.n_real; ++i)
        if (member(k, i)) { sum += p.vx[i]; ++count; }
      REQUIRE(count > 0);
      speed[k].push_back(sum / count);
    }
  }
  double arrival[3];
  for (int k = 0; k < 3; ++k) {
    const double top = *std::max_element(speed[k].begin(), speed[k].end());
    REQUIRE(top > 0.5 * v0);
    arrival[k] = -1;  // linear interpolation between steps (a step is ~2 % of the travel)
    for (std::size_t q = 1; q < times.size() && arrival[k] < 0; ++q)
      if (speed[k][q] >= 0.5 * top)
        arrival[k] = times[q - 1] + (0.5 * top - speed[k][q - 1]) / (speed[k][q] - speed[k][q - 1]) *
                                        (times[q] - times[q - 1]);
  }
  const double c = (stations[2] - stations[0]) / (arrival[2] - arrival[0]);
  INFO("measured " << c << " m/s");
  // Measured 6092 m/s (-2.4 %); 3 % is the criterion.
  CHECK(c == Approx(c_theory).epsilon(0.03));
}

TEST_CASE("Tensile instability: uniform under tension with the artificial stress, clumping without",
          "[verification][sph]") {
  // A block at 2 % volumetric tension (density 0.98 rho0, p = -2.3 GPa from the
  // EOS), held on its outer two layers, with a random velocity perturbation of
  // 0.5 m/s. Standard SPH pulls particle pairs together under tension
  // (Swegle et al. 1995); Gray-Monaghan-Swift artificial stress keeps them apart.
  const MaterialModel m = elastic_ti64();
  auto min_distance = [&](double epsilon) {
    SphOptions o;
    o.spacing = 1e-5;
    o.artificial_stress = epsilon;
    SphTarget s(m, o);
    const double d = o.spacing;
    const int N = 12;
    fill_box(s.particles(), m, d, {0, N * d, 0, N * d, 0, N * d});
    Particles& p = s.particles();
    p.mat.resize(p.n_real, m);
    std::uint64_t state = 7;
    for (std::size_t i = 0; i < p.n_real; ++i) {
      p.mat.density[i] = 0.98 * m.rho0;
      p.mass[i] = p.mat.density[i] * d * d * d;
      p.mat.pressure[i] = -m.rho0 * m.eos.C0_m_s * m.eos.C0_m_s * 0.02;
      const bool edge = p.x[i] < 2 * d || p.x[i] > (N - 2) * d || p.y[i] < 2 * d || p.y[i] > (N - 2) * d ||
                        p.z[i] < 2 * d || p.z[i] > (N - 2) * d;
      p.fixed[i] = edge ? kFixAll : 0;
      state = state * 6364136223846793005ULL + 1442695040888963407ULL;
      if (!edge) {
        p.vx[i] = 0.5 * (((state >> 33) % 1000) / 500.0 - 1.0);
        p.vy[i] = 0.5 * (((state >> 13) % 1000) / 500.0 - 1.0);
      }
    }
    s.initialize();
    for (int k = 0; k < 2000; ++k) REQUIRE(s.step().ok);
    double closest = 1e9;
    const auto& nl = s.neighbours();
    for (std::size_t i = 0; i < p.n_real; ++i) {
      if (p.fixed[i]) continue;
      for (std::size_t k = nl.begin(i); k < nl.end(i); ++k) {
        const int j = nl.index()[k];
        closest = std::min(closest, std::hypot(std::hypot(p.x[j] - p.x[i], p.y[j] - p.y[i]), p.z[j] - p.z[i]));
      }
    }
    return closest / d;
  };
  const double with_remedy = min_distance(0.3), without = min_distance(0.0);
  INFO("closest pair / spacing: with artificial stress " << with_remedy << ", without " << without);
  CHECK(with_remedy > 0.85);  // measured 0.898
  CHECK(without < 0.75);      // measured 0.700: pairs clump
}

namespace {

struct ShockMeasurement {
  double shock_speed = 0;      // between two stations [m/s]
  double plateau_speed = 0;    // particle velocity behind the front at the far station [m/s]
};

// One-dimensional-strain plate impact: a piston (the first three layers,
// moving at u_p from t = 0) drives a shock along a strengthless column whose
// lateral velocity is held at zero (uniaxial strain). The shock arrival at a
// station is where its mean velocity crosses u_p / 2.
ShockMeasurement plate_impact(double u_p, double av_alpha) {
  MaterialModel m = elastic_ti64();
  m.G = 0;  // hydrodynamic: the Hugoniot is the EOS's
  m.heating = false;
  SphOptions o;
  o.spacing = 1e-5;
  o.artificial_stress = 0;
  o.av_alpha = av_alpha;
  SphTarget s(m, o);
  const double d = o.spacing;
  const int length = 90;
  fill_box(s.particles(), m, d, {0, length * d, 0, 6 * d, 0, 6 * d});
  Particles& p = s.particles();
  for (std::size_t i = 0; i < p.n_real; ++i) {
    p.fixed[i] = kFixY | kFixZ;
    if (p.x[i] < 3 * d) {
      p.fixed[i] = kFixAll;
      p.vx[i] = u_p;
    }
  }
  s.initialize();
  const double stations[2] = {30.5 * d, 60.5 * d};
  // Members by creation position, found every step: the solver reorders its particles by cell.
  auto member = [&](int k, std::size_t i) { return std::fabs(p.x0[i] - stations[k]) < 0.1 * d; };
  const double us_theory = m.eos.C0_m_s + m.eos.S * u_p;
  std::vector<double> times, speed[2];
  while (s.time() < (stations[1] + 15 * d) / us_theory) {
    REQUIRE(s.step().ok);
    times.push_back(s.time());
    for (int k = 0; k < 2; ++k) {
      double sum = 0;
      int count = 0;
      for (std::size_t i = 0; i < p.n_real; ++i)
        if (member(k, i)) { sum += p.vx[i]; ++count; }
      REQUIRE(count > 0);
      speed[k].push_back(sum / count);
    }
  }
  double arrival[2];
  for (int k = 0; k < 2; ++k) {
    arrival[k] = -1;
    for (std::size_t q = 1; q < times.size() && arrival[k] < 0; ++q)
      if (speed[k][q] >= 0.5 * u_p)
        arrival[k] = times[q - 1] + (0.5 * u_p - speed[k][q - 1]) / (speed[k][q] - speed[k][q - 1]) *
                                        (times[q] - times[q - 1]);
    REQUIRE(arrival[k] > 0);
  }
  ShockMeasurement r;
  r.shock_speed = (stations[1] - stations[0]) / (arrival[1] - arrival[0]);
  r.plateau_speed = speed[1].back();
  return r;
}

}  // namespace

TEST_CASE("Plate impact: the shock travels at C0 + S u_p within 0.5 %", "[verification][sph]") {
  // Measured (alpha = 1): -0.14 % at 200 m/s, -0.17 % at 500, -0.05 % at 1000;
  // the plateau behind the front within 1.6 % of u_p (momentum jump
  // condition). Tolerances about three times the largest. The Hugoniot comes
  // from the material file's constants (VERIFICATION.md: U_s = 5233 m/s at
  // u_p = 100 m/s), not from the engine's model, so a misread C0 or S fails.
  const MaterialData d = load_material_file(std::string(EROSION_SOURCE_DIR) + "/cases/materials/ti6al4v-elastic.json");
  REQUIRE(d.eos.C0_m_s + d.eos.S * 100.0 == Approx(5233).epsilon(1e-3));
  for (double u_p : {200.0, 500.0, 1000.0}) {
    const double us_theory = d.eos.C0_m_s + d.eos.S * u_p;
    const ShockMeasurement r = plate_impact(u_p, 1.0);
    INFO("u_p " << u_p << ": U_s " << r.shock_speed << " vs " << us_theory << ", plateau " << r.plateau_speed);
    CHECK(r.shock_speed == Approx(us_theory).epsilon(0.005));
    CHECK(r.plateau_speed == Approx(u_p).epsilon(0.03));
  }
}

TEST_CASE("Coulomb friction: a sliding oblique impact transfers mu of the normal impulse and spins the sphere",
          "[verification][sph]") {
  // A rigid sphere slides throughout its contact when the slip speed at the
  // contact point stays positive: v_t - (1 + 5/2) mu dv_n > 0 (here 40 - 14
  // m/s). Then the tangential impulse is mu times the normal one, and the
  // spin is omega R = (5/2) mu dv_n (I = 2/5 m R^2). Measured: dv_t / dv_n =
  // 0.0996 (-0.4 %), omega R = 9.98 m/s against 9.96 (+0.2 %), energy 2e-5.
  const MaterialModel m = elastic_ti64();
  const double mu = 0.1;
  SphOptions o;
  o.spacing = 1.3e-5;
  o.symmetry_y = true;
  o.artificial_stress = 0;
  SphTarget s(m, o, mu);
  fill_box(s.particles(), m, o.spacing, {-2e-4, 2.6e-4, 0, 1.56e-4, -1.56e-4, 0}, -1.56e-4 + 2 * o.spacing);
  RigidSphere b;
  b.radius = 2.5e-4;
  b.mass = 7890 * 4.0 / 3.0 * M_PI * std::pow(2.5e-4, 3);
  b.z = b.radius + 1e-7;
  b.vx = 40;
  b.vz = -20;
  s.add_sphere(b);
  s.initialize();
  while (!(s.spheres()[0].touched && !s.spheres()[0].in_contact)) REQUIRE(s.step().ok);
  const RigidSphere& e = s.spheres()[0];
  const double dvn = e.vz - b.vz, dvt = b.vx - e.vx;
  INFO("dv_n " << dvn << ", dv_t " << dvt << ", omega R " << e.wy * e.radius << " m/s, energy error "
               << s.energy().balance_error());
  REQUIRE(dvn > 30.0);  // it bounced
  CHECK(dvt / dvn == Approx(mu).epsilon(0.05));
  CHECK(e.wy * e.radius == Approx(2.5 * mu * dvn).epsilon(0.05));
  CHECK(std::fabs(s.energy().balance_error()) < 0.01);
}

TEST_CASE("An eroded (failed) particle flies on ballistically and no intact particle feels it", "[verification][sph]") {
  // The reference study removes failed material; kept in the sums, a failed
  // particle moving through the block would be braked by the artificial
  // viscosity and would push its neighbours.
  const MaterialModel m = elastic_ti64();
  SphOptions o;
  o.spacing = 1e-5;
  SphTarget s(m, o);
  fill_box(s.particles(), m, o.spacing, {-5e-5, 5e-5, -5e-5, 5e-5, -1e-4, 0});
  s.initialize();
  Particles& p = s.particles();
  std::size_t k = 0;  // the particle nearest the block's centre
  for (std::size_t i = 0; i < p.n_real; ++i)
    if (std::hypot(p.x[i], p.y[i], p.z[i] + 5e-5) < std::hypot(p.x[k], p.y[k], p.z[k] + 5e-5)) k = i;
  p.mat.failed[k] = 1;
  p.vx[k] = 50.0;
  const double x0 = p.x[k];
  const std::int32_t id = p.origin[k];  // the solver may reorder its particles: follow this one by origin
  double t = 0;
  for (int n = 0; n < 200; ++n) {
    REQUIRE(s.step().ok);
    t = s.time();
  }
  k = std::find(p.origin.begin(), p.origin.begin() + p.n_real, id) - p.origin.begin();
  REQUIRE(k < p.n_real);
  CHECK(p.vx[k] == 50.0);
  CHECK(p.vy[k] == 0.0);
  CHECK(p.vz[k] == 0.0);
  CHECK(p.x[k] - x0 == Approx(50.0 * t).epsilon(1e-12));
  double fastest_other = 0;
  for (std::size_t i = 0; i < p.n_real; ++i)
    if (i != k) fastest_other = std::max(fastest_other, std::hypot(p.vx[i], p.vy[i], p.vz[i]));
  CHECK(fastest_other == 0.0);
}

TEST_CASE("Settling damps the target to rest and books exactly the kinetic energy it removes", "[verification][sph]") {
  // A plastic impact rings the block; then the settling damping (rate r)
  // scales every velocity by exp(-r dt) per step. Its work enters the
  // ledger as `settling`: the balance error must not move while the target
  // comes to rest, and the kinetic energy must fall at least as fast as
  // exp(-2 r t) would take it alone minus what the forces feed back.
  const MaterialModel m = MaterialModel::from(load_material_file(std::string(EROSION_SOURCE_DIR) + "/cases/materials/ti6al4v.json"));
  SphOptions o;
  o.spacing = 1e-5;
  o.symmetry_y = true;
  SphTarget s(m, o);
  const double w = 1.2e-4;
  fill_box(s.particles(), m, o.spacing, {-w, w, 0.0, w, -w, 0}, -w + 2 * o.spacing);
  RigidSphere b;
  b.radius = 1e-4;
  b.mass = 7890 * 4.0 / 3.0 * M_PI * std::pow(1e-4, 3);
  b.z = b.radius + 1e-7;
  b.vz = -100;
  s.add_sphere(b);
  s.initialize();
  while (!(s.spheres()[0].touched && !s.spheres()[0].in_contact && s.spheres()[0].vz > 0)) REQUIRE(s.step().ok);
  s.spheres()[0].active = false;
  const double before = s.energy().balance_error(), ke0 = s.energy().kinetic_target;
  REQUIRE(ke0 > 1e-3 * s.energy().initial);  // the block rings
  const double rate = 3076.0 / b.radius;      // c_s / R, as the scene builder sets it
  s.set_settling(rate, std::vector<std::uint8_t>(s.particles().n_real, 1));
  const double t0 = s.time();
  while (s.time() - t0 < 8.0 / rate) REQUIRE(s.step().ok);
  INFO("balance error " << before << " -> " << s.energy().balance_error() << ", settling "
                        << s.energy().settling / s.energy().initial << " of the initial energy");
  CHECK(std::fabs(s.energy().balance_error() - before) < 3e-4);  // measured 8e-5; unbooked: 2.3e-3
  CHECK(s.energy().settling > 0.5 * ke0);
  CHECK(s.energy().kinetic_target < 0.05 * ke0);
}

TEST_CASE("The AVX2 and AVX-512 pair sums give the same bits as the portable ones", "[sph]") {
  // All paths sum the same eight lanes in the same order with the same
  // roundings (no FMA in any), so the wide paths are a speed-up only. A
  // plastic half-model impact: ghosts, artificial stress in the tensile rim,
  // padded pair ranges, pairs selected eight at a time.
  const MaterialModel m = MaterialModel::from(load_material_file(std::string(EROSION_SOURCE_DIR) + "/cases/materials/ti6al4v.json"));
  auto simulate = [&](PairPath path) {
    const PairPath ran = set_pair_path(path);
    SphOptions o;
    o.spacing = 1e-5;
    o.symmetry_y = true;
    auto s = std::make_unique<SphTarget>(m, o);
    fill_box(s->particles(), m, o.spacing, {-1.2e-4, 1.2e-4, 0, 1.2e-4, -1e-4, 0});
    const RigidSphere b = steel_sphere(60, -200);
    s->add_sphere(b);
    s->initialize();
    for (int k = 0; k < 500; ++k) REQUIRE(s->step().ok);
    set_pair_path(PairPath::kWidest);
    return std::make_pair(ran, std::move(s));
  };
  const auto portable = simulate(PairPath::kPortable);
  REQUIRE(portable.first == PairPath::kPortable);
  const Particles& a = portable.second->particles();
  double peak_strain = 0;
  for (std::size_t i = 0; i < a.n_real; ++i) peak_strain = std::max(peak_strain, a.mat.plastic_strain[i]);
  INFO("largest plastic strain " << peak_strain);
  CHECK(peak_strain > 0.05);  // the impact did yield the target
  for (PairPath path : {PairPath::kAvx2, PairPath::kAvx512}) {
    const auto wide = simulate(path);
    if (wide.first != path) {
      WARN("no " << pair_path_name(path) << " on this processor: compared " << pair_path_name(wide.first) << " instead");
    }
    INFO(pair_path_name(wide.first) << " against the portable path");
    const Particles& b = wide.second->particles();
    CHECK(a.x == b.x);
    CHECK(a.vz == b.vz);
    CHECK(a.mat.plastic_strain == b.mat.plastic_strain);
    CHECK(a.mat.damage == b.mat.damage);
    CHECK(a.mat.sxy == b.mat.sxy);
    CHECK(portable.second->energy().total() == wide.second->energy().total());
    CHECK(portable.second->dt() == wide.second->dt());
    CHECK(portable.second->spheres()[0].z == wide.second->spheres()[0].z);
  }
}

TEST_CASE("Neighbour list on a limited grid: debris far outside falls into the boundary cells, the pairs stay exact",
          "[sph]") {
  // A 10^3 lattice of spacing 1 and a few points far off (debris): with the
  // grid limited to the lattice plus a margin, every point's neighbours are
  // exactly those a brute-force search finds; the grid's cells are not
  // stretched by the debris.
  std::vector<double> x, y, z;
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j)
      for (int k = 0; k < 10; ++k) {
        x.push_back(i + 0.01 * j);
        y.push_back(j);
        z.push_back(-k);
      }
  const double far[][3] = {{500, 3, -4}, {-300, -200, 40}, {9.5, 9.5, 1.2}, {4, 12.1, -3}, {500.4, 3.2, -4.1}};
  for (const auto& p : far) {
    x.push_back(p[0]);
    y.push_back(p[1]);
    z.push_back(p[2]);
  }
  const std::size_t n = x.size();
  const double radius = 1.6;
  sph::NeighbourList list;
  const double lo[3] = {-2, -2, -11}, hi[3] = {11, 11, 2};
  list.limit_grid(lo, hi);
  list.build(x.data(), y.data(), z.data(), n, n, radius);
  std::size_t pairs = 0;
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<std::int32_t> got(list.index() + list.begin(i), list.index() + list.end(i)), want;
    for (std::size_t j = 0; j < n; ++j) {
      const double dx = x[j] - x[i], dy = y[j] - y[i], dz = z[j] - z[i];
      if (j != i && dx * dx + dy * dy + dz * dz < radius * radius) want.push_back(static_cast<std::int32_t>(j));
    }
    std::sort(got.begin(), got.end());
    INFO("point " << i);
    REQUIRE(got == want);
    pairs += got.size();
  }
  CHECK(pairs > 10000);
  // The two far points near each other find each other; the far ones none of the lattice.
  CHECK(list.end(n - 1) - list.begin(n - 1) == 1);
}
