// SPH-FE coupling verification: a pulse crossing the tied interface, and
// momentum of particles + nodes + sphere.
#include <omp.h>

#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <vector>

#include "coupling/tie.hpp"
#include "fe/fe_body.hpp"
#include "sweeps/material_json.hpp"
#include "sph/lattice.hpp"
#include "contact/sphere_contact.hpp"
#include "sph_target.hpp"

using namespace erosion;

namespace {

MaterialModel ti64(const char* name) {
  MaterialModel model = MaterialModel::from(load_material_file(std::string(EROSION_SOURCE_DIR) + "/cases/materials/" + name));
  return model;
}

// A block 400 x 400 x 200 um around a hole of 120 x 120 x 60 um (the SPH
// zone) with elements of the spacing e next to it, growing by 1.3.
fe::GradedBlockSpec zone_block(double e) {
  fe::GradedBlockSpec g;
  g.half_width = 2e-4;
  g.depth = 2e-4;
  g.fine_half_width = 6e-5;
  g.fine_depth = 6e-5;
  g.fine_size = e;
  g.growth = 1.3;
  g.half_model = false;
  g.hole = true;
  return g;
}

// A 100 um steel sphere just above the zone, at 108 m/s and 22 deg off the normal.
RigidSphere oblique_sphere() {
  RigidSphere b;
  b.radius = 5e-5;
  b.mass = 7890 * 4.0 / 3.0 * M_PI * std::pow(5e-5, 3);
  b.z = b.radius + 1e-7;
  b.x = 2e-5;
  b.vz = -100;
  b.vx = 40;
  return b;
}

}  // namespace

TEST_CASE("A plane pulse crosses from SPH into FE: transmitted within 10 %, reflected energy under 10 %",
          "[verification][coupling]") {
  // A column 6 x 6 spacings across in uniaxial strain: SPH on top (60
  // spacings), tied to hex8 below (60 elements, damped bottom). A sin^2
  // piston pulse, 20 spacings long, enters at the top. Incident amplitude at
  // 14.5 spacings above the interface, transmitted 15 elements below it.
  // Measured: transmitted / incident 0.94, reflected amplitude 5.8 % (0.3 %
  // of the energy). The pulse loses ~10 % of its amplitude per 25 spacings
  // of SPH travel to the artificial viscosity (alpha = 1), which is most of
  // the 6 % difference.
  MaterialModel m = ti64("ti6al4v-elastic.json");
  m.failure = false;
  m.heating = false;
  const double e = 1e-5;
  fe::GradedBlockSpec g;
  g.half_width = g.fine_half_width = 3 * e;
  g.depth = 120 * e;
  g.fine_depth = 60 * e;
  g.fine_size = e;
  g.growth = 1.0;
  g.half_model = false;
  g.hole = true;
  g.absorbing_sides = false;
  fe::FeOptions fo;
  fe::FeBody body(m, fo, fe::build_graded_block(g));
  for (std::size_t a = 0; a < body.nodes(); ++a) body.fixed[a] = fe::kNodeFixX | fe::kNodeFixY;
  sph::SphOptions so;
  so.spacing = e;
  so.artificial_stress = 0;
  testing::SphTarget s(m, so);
  sph::Particles& p = s.particles();
  sph::fill_box(p, m, e, {-3 * e, 3 * e, -3 * e, 3 * e, -60 * e, 0});
  // The piston and the station by creation position, found every step: the solver reorders its particles by cell.
  auto piston = [&](std::size_t i) { return p.z0[i] > -3 * e; };
  auto station = [&](std::size_t i) { return std::fabs(p.z0[i] + 45.5 * e) < 0.1 * e; };
  for (std::size_t i = 0; i < p.n_real; ++i) p.fixed[i] = piston(i) ? sph::kFixAll : sph::kFixX | sph::kFixY;
  coupling::Tie tie(body);
  REQUIRE(tie.tie(p, 0.75 * e) == 36);  // the bottom layer of 6 x 6 particles
  s.attach(&body, &tie);
  s.initialize();
  const double c = m.wave_speed(m.rho0), duration = 20 * e / c;
  std::vector<std::size_t> fe_station;
  for (std::size_t a = 0; a < body.nodes(); ++a)
    if (std::fabs(body.z[a] + 75 * e) < 0.1 * e) fe_station.push_back(a);
  REQUIRE(!fe_station.empty());
  double incident = 0, reflected = 0, transmitted = 0;
  while (s.time() < 130 * e / c) {
    const double t = s.time() + 0.5 * s.dt();
    const double sn = t < duration ? std::sin(M_PI * t / duration) : 0.0;
    for (std::size_t i = 0; i < p.n_real; ++i)
      if (piston(i)) p.vz[i] = -sn * sn;
    REQUIRE(s.step().ok);
    double vs = 0, vf = 0;
    int in_station = 0;
    for (std::size_t i = 0; i < p.n_real; ++i)
      if (station(i)) { vs += p.vz[i]; ++in_station; }
    REQUIRE(in_station > 0);
    for (std::size_t a : fe_station) vf += body.vz[a];
    vs /= in_station;
    vf /= fe_station.size();
    const double tc = s.time() * c / e;  // time in spacings of travel
    if (tc < 72) incident = std::max(incident, -vs);  // the incident pulse passes in [45, 66]
    if (tc > 72) reflected = std::max(reflected, std::fabs(vs));  // the reflection returns in [74, 95]
    transmitted = std::max(transmitted, -vf);
  }
  INFO("incident " << incident << ", transmitted " << transmitted << ", reflected " << reflected << " m/s");
  CHECK(transmitted / incident == Approx(1.0).epsilon(0.10));
  CHECK((reflected / incident) * (reflected / incident) < 0.10);  // energy goes as the amplitude squared
}

TEST_CASE("Momentum of SPH particles, FE nodes and sphere is conserved to round-off", "[verification][coupling]") {
  // A free SPH zone tied into a free mesh (no dampers, nothing held), hit by a sphere.
  const MaterialModel m = ti64("ti6al4v.json");
  const double e = 1e-5;
  fe::GradedBlockSpec g = zone_block(e);
  g.absorbing_bottom = g.absorbing_sides = false;
  fe::FeBody body(m, fe::FeOptions{}, fe::build_graded_block(g));
  sph::SphOptions so;
  so.spacing = e;
  testing::SphTarget s(m, so);
  sph::fill_box(s.particles(), m, e, {-6e-5, 6e-5, -6e-5, 6e-5, -6e-5, 0});
  coupling::Tie tie(body);
  REQUIRE(tie.tie(s.particles(), 0.75 * e) > 0);
  s.attach(&body, &tie);
  const RigidSphere b = oblique_sphere();
  s.add_sphere(b);
  s.initialize();
  double p0[3];
  s.total_momentum(p0);
  const double scale = b.mass * 108.0;
  for (int k = 0; k < 500; ++k) REQUIRE(s.step().ok);
  REQUIRE(s.spheres()[0].touched);
  double p1[3];
  s.total_momentum(p1);
  for (int d = 0; d < 3; ++d) {
    INFO("component " << d << ": " << p0[d] << " -> " << p1[d]);
    CHECK(std::fabs(p1[d] - p0[d]) < 1e-10 * scale);
  }
  // The energy ledger closes too (contact, viscosity, hourglass, internal, kinetic).
  CHECK(std::fabs(s.energy().balance_error()) < 0.02);
}

TEST_CASE("Particles in a shuffled order are reordered by cell once and give the lattice-order answer",
          "[coupling]") {
  // Memory order is a speed matter only: the same coupled impact with its
  // particles created in a random order is reordered at the first list build
  // (the tie follows its particles), and ends where the lattice-ordered run
  // does, to round-off (sums run in another order).
  const MaterialModel m = ti64("ti6al4v.json");
  const double e = 1e-5;
  fe::GradedBlockSpec g = zone_block(e);
  struct Outcome {
    double sphere_vz, sphere_x, peak_force, mesh_kinetic;
    std::size_t reorders;
  };
  auto simulate = [&](bool shuffle) {
    fe::FeBody body(m, fe::FeOptions{}, fe::build_graded_block(g));
    sph::SphOptions so;
    so.spacing = e;
    testing::SphTarget s(m, so);
    sph::Particles& p = s.particles();
    sph::fill_box(p, m, e, {-6e-5, 6e-5, -6e-5, 6e-5, -6e-5, 0});
    if (shuffle) {
      std::vector<std::int32_t> order(p.n_real);
      for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<std::int32_t>(i);
      std::uint64_t state = 11;
      for (std::size_t i = order.size() - 1; i > 0; --i) {  // Fisher-Yates with a fixed LCG
        state = state * 6364136223846793005ULL + 1442695040888963407ULL;
        std::swap(order[i], order[(state >> 33) % (i + 1)]);
      }
      std::vector<double> s1;
      std::vector<std::uint8_t> s8;
      std::vector<std::int32_t> s32;
      p.permute(order.data(), s1, s8, s32);
    }
    coupling::Tie tie(body);
    REQUIRE(tie.tie(p, 0.75 * e) > 0);
    s.attach(&body, &tie);
    const RigidSphere b = oblique_sphere();
    s.add_sphere(b);
    s.initialize();
    for (int k = 0; k < 500; ++k) REQUIRE(s.step().ok);
    REQUIRE(s.spheres()[0].touched);
    return Outcome{s.spheres()[0].vz, s.spheres()[0].x, s.spheres()[0].peak_force, body.kinetic_energy(),
                   s.reorders()};
  };
  const Outcome lattice = simulate(false), shuffled = simulate(true);
  CHECK(lattice.reorders == 0);  // creation order is already a good one
  CHECK(shuffled.reorders == 1);
  INFO("sphere vz " << lattice.sphere_vz << " / " << shuffled.sphere_vz << " m/s");
  CHECK(shuffled.sphere_vz == Approx(lattice.sphere_vz).epsilon(1e-9));
  CHECK(shuffled.sphere_x == Approx(lattice.sphere_x).epsilon(1e-12));
  CHECK(shuffled.peak_force == Approx(lattice.peak_force).epsilon(1e-9));
  CHECK(shuffled.mesh_kinetic == Approx(lattice.mesh_kinetic).epsilon(1e-8));
}

TEST_CASE("A coupled impact gives the same bits on one thread and on two", "[coupling]") {
  // The sums the dynamics read (pairs, elements, the spheres' resultants, the
  // neighbour list built on all threads) do not depend on the thread count.
  // (Here the sphere's contacts fall in one thread's range, so this run does
  // not catch an order-dependent contact resultant: the next test does.)
  // SPH zone tied into a mesh, sphere, friction.
  const MaterialModel m = ti64("ti6al4v.json");
  const double e = 1e-5;
  struct Outcome {
    std::vector<double> x, vz, node_z;
    double sphere_z, sphere_wy;
  };
  auto simulate = [&](int threads) {
    omp_set_num_threads(threads);
    fe::FeBody body(m, fe::FeOptions{}, fe::build_graded_block(zone_block(e)));
    sph::SphOptions so;
    so.spacing = e;
    so.resort_by_cell = false;  // lattice order: the surface's particles spread over both threads' ranges
    testing::SphTarget s(m, so, 0.2);
    sph::fill_box(s.particles(), m, e, {-6e-5, 6e-5, -6e-5, 6e-5, -6e-5, 0});
    coupling::Tie tie(body);
    REQUIRE(tie.tie(s.particles(), 0.75 * e) > 0);
    s.attach(&body, &tie);
    s.add_sphere(oblique_sphere());
    s.initialize();
    for (int k = 0; k < 400; ++k) REQUIRE(s.step().ok);
    REQUIRE(s.spheres()[0].touched);
    const sph::Particles& p = s.particles();
    Outcome o{std::vector<double>(p.x.begin(), p.x.begin() + p.n_real),
              std::vector<double>(p.vz.begin(), p.vz.begin() + p.n_real), body.z, s.spheres()[0].z,
              s.spheres()[0].wy};
    omp_set_num_threads(1);
    return o;
  };
  const Outcome one = simulate(1), two = simulate(2);
  CHECK(one.x == two.x);
  CHECK(one.vz == two.vz);
  CHECK(one.node_z == two.node_z);
  CHECK(one.sphere_z == two.sphere_z);
  CHECK(one.sphere_wy == two.sphere_wy);
  CHECK(one.sphere_wy != 0.0);  // friction turned the sphere
}

TEST_CASE("A sphere's contact resultant has the same bits on one thread and on two", "[coupling]") {
  // 8000 particles, all inside a large sphere's reach, with scattered
  // velocities: an OpenMP reduction summed them in two halves on two threads
  // and one run on one, and the sphere's force differed in its last bits
  // (the crater of a 10 um case moved in its 12th digit between 1 and 2 threads).
  const MaterialModel m = ti64("ti6al4v.json");
  const double e = 1e-5;
  sph::Particles p;
  sph::fill_box(p, m, e, {-1e-4, 1e-4, -1e-4, 1e-4, -2e-4, 0});
  REQUIRE(p.n_real == 8000);
  p.mat.resize(p.n_real, m);
  for (std::size_t i = 0; i < p.n_real; ++i) {
    p.vx[i] = 3.0 * std::sin(1e5 * p.x[i] + 7e4 * p.z[i]);
    p.vz[i] = -2.0 * std::cos(9e4 * p.y[i]);
  }
  auto resultant = [&](int threads) {
    omp_set_num_threads(threads);
    std::vector<RigidSphere> spheres(1);
    RigidSphere& b = spheres[0];
    b.radius = 1e-3;
    b.mass = 1e-5;
    b.z = b.radius - 3e-4;  // every particle inside its reach
    b.vz = -50;
    b.active = true;
    std::vector<double> fcon(3 * p.n_real);
    sph::Particles q = p;
    ContactOptions o;
    o.friction = 0.2;
    reset_sphere_forces(spheres);
    contact_spheres_particles(spheres, q, fcon.data(), e, o, 1e-10, false);
    omp_set_num_threads(1);
    return std::vector<double>{b.fx, b.fy, b.fz, b.tx, b.ty, b.tz};
  };
  const std::vector<double> one = resultant(1), two = resultant(2);
  INFO("Fz " << one[2] << " and " << two[2] << ", difference " << one[2] - two[2]);
  CHECK(one[2] > 0.0);  // the particles push the sphere up
  CHECK(one == two);
}
