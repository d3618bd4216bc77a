// Subcycling of the mesh (issue 24, item 1): elements stepped at 2^L times
// the loop's step, nodes at the finest level of their elements.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <omp.h>

#include "api/material_data.hpp"
#include "core/state_archive.hpp"
#include "fe/fe_body.hpp"
#include "fe/nested_mesh.hpp"
#include "elastic_ti64.hpp"
#include "seam_column.hpp"

using namespace erosion;
using namespace erosion::fe;

namespace {

NestedBlockSpec free_block_spec() {  // 10 um cubes in the middle, four shells of 2 elements
  NestedBlockSpec s;
  s.fine_size = 10e-6;
  s.fine_half_width = 40e-6;
  s.fine_depth = 30e-6;
  s.half_width = 300e-6;
  s.depth = 250e-6;
  s.half_model = false;
  s.hole = false;
  s.layers = 2;
  return s;
}

// The loop's leapfrog on one body: kick by half the last and the next step.
struct Stepper {
  FeBody& b;
  double t = 0, dt = 0, dt_prev = 0;
  bool first = true;
  explicit Stepper(FeBody& body, bool start = true) : b(body) {
    if (!start) return;  // (a restored body: the clock is set by hand)
    b.compute_forces(0.0, 0.0);
    dt = b.stable_dt();
  }
  void step() {
    b.kick(first ? 0.5 * dt : 0.5 * (dt_prev + dt), dt);
    first = false;
    b.drift(dt);
    t += dt;
    REQUIRE(b.compute_forces(dt, t));
    dt_prev = dt;
    dt = b.stable_dt();
  }
};

void shear_and_compress(FeBody& b) {  // a smooth field, the same at every node
  double w = 0;
  for (std::size_t a = 0; a < b.nodes(); ++a) w = std::max(w, b.x[a]);
  for (std::size_t a = 0; a < b.nodes(); ++a) {
    b.vx[a] = 0.5 * std::sin(M_PI * b.z[a] / w);
    b.vz[a] = 0.3 * std::cos(M_PI * b.x[a] / w);
  }
}

MaterialModel ti64_model() {
  return MaterialModel::from(load_material_file(std::string(EROSION_SOURCE_DIR) + "/cases/materials/ti6al4v.json"));
}

FeOptions plastic_shear_options() {  // the bit-for-bit tests' plastic shear: 4 levels, the stiffness form
  FeOptions o;
  o.subcycle_levels = 4;
  o.hourglass_form = HourglassForm::stiffness;
  o.hourglass = 0.05;
  return o;
}

}  // namespace

TEST_CASE("Subcycling: a free nested block keeps its energy within 0.5 % and steps its coarse shells less often",
          "[fe][subcycle]") {
  // No dampers: kinetic + internal + what hourglass control and bulk
  // viscosity took must stay the initial kinetic energy. Read at a step
  // where all levels are in step (2048 steps, cycles of 16), with the
  // kinetic energy of the leapfrog at that time, sum m v- . v+ / 2 over the
  // kick (the half-step velocities of a level-4 node are 16 steps apart: the
  // square of either would be off by far more than the books).
  const HexMesh mesh = build_nested_block(free_block_spec());
  FeOptions o;
  o.dampers = false;
  FeOptions s = o;
  s.subcycle_levels = 4;
  FeBody single(elastic_ti64(), o, mesh), multi(elastic_ti64(), s, mesh);
  shear_and_compress(single);
  shear_and_compress(multi);
  const double e0 = multi.kinetic_energy();
  Stepper a(single), b(multi);
  // The ledger's reading at every step (kinetic_energy(): each node's
  // velocity read where the single step would have it; the coarse elements'
  // internal energy as of their last update).
  double worst_ledger = 0, worst_ledger_single = 0;
  auto ledger = [&](const FeBody& f) {
    return (f.kinetic_energy() + f.internal_energy() + f.energy().hourglass + f.energy().viscous) / e0 - 1;
  };
  for (int i = 0; i < 2048; ++i) {
    a.step();
    b.step();
    worst_ledger = std::max(worst_ledger, std::fabs(ledger(multi)));
    worst_ledger_single = std::max(worst_ledger_single, std::fabs(ledger(single)));
  }
  auto books = [&](Stepper& st) {
    FeBody& f = st.b;
    const std::vector<double> ux = f.vx, uy = f.vy, uz = f.vz;
    f.kick(0.5 * (st.dt_prev + st.dt), st.dt);
    double k = 0;
    for (std::size_t n = 0; n < f.nodes(); ++n)
      if (!f.is_hanging(n)) k += 0.5 * f.mass[n] * (ux[n] * f.vx[n] + uy[n] * f.vy[n] + uz[n] * f.vz[n]);
    return (k + f.internal_energy() + f.energy().hourglass + f.energy().viscous) / e0 - 1;
  };
  const std::vector<std::size_t> levels = multi.elements_per_level();
  const double updates_per_step = multi.element_updates() / 2049.0;
  const double err_single = books(a), err_multi = books(b);
  INFO("elements per level " << levels[0] << "/" << levels[1] << "/" << levels[2] << "/" << levels[3] << "/"
                             << levels[4] << " of " << multi.elements() << "; updates per step " << updates_per_step
                             << "; books " << err_multi << " (single step " << err_single << "); hourglass "
                             << multi.energy().hourglass / e0 << " (single step " << single.energy().hourglass / e0
                             << "); worst ledger reading " << worst_ledger << " (single step " << worst_ledger_single
                             << ")");
  // Measured: books +2.9e-3 (single step +1.8e-4; +1.4e-2 when the viscous
  // work was booked at the new force alone); hourglass work within 0.5 % of
  // the single step's. The 0.5 % of issue 24 and 3 %. The ledger's reading
  // between the levels' steps is rougher in this block, a third of whose
  // energy goes into hourglass modes that swing within a coarse step:
  // worst 2.2 % (single step 0.67 %; reading the half-step velocities as
  // they are and the levels' energies as of their last update: 3.6 %).
  // In the erosion cases it stays under 0.3 % (bench/subcycle.md).
  CHECK(std::fabs(err_multi) < 0.005);
  CHECK(worst_ledger < 0.03);
  CHECK(multi.energy().hourglass == Approx(single.energy().hourglass).epsilon(0.03));
  CHECK(std::count_if(levels.begin(), levels.end(), [](std::size_t n) { return n > 0; }) >= 3);
  CHECK(updates_per_step < 0.7 * static_cast<double>(multi.elements()));
}

TEST_CASE("Subcycling: a P pulse crossing a 2:1 seam and a level interface reflects less than 2 % of its energy",
          "[verification][fe][subcycle]") {
  // seam_column.hpp's pulse (1-D strain, fine elements h, coarse 2h),
  // subcycled: the coarse elements step at twice the fine step (one coarse
  // layer at the seam stays fine: its top nodes are masters).
  FeOptions o;
  o.subcycle_levels = 3;
  const SeamPulse p = seam_pulse(elastic_ti64(), o);
  REQUIRE(p.stable);
  const std::vector<std::size_t>& levels = p.elements_per_level;
  const double R = p.reflected / p.incident;
  INFO("reflected share " << R << "; elements per level " << levels[0] << "/" << levels[1] << "/" << levels[2]);
  REQUIRE(levels[1] >= 118);  // the coarse column (120 elements) steps at 2 dt
  CHECK(R < 0.02);  // measured 1.8e-4 (single step 1.0e-4)
}

TEST_CASE("Subcycling: a uniform block has one level and the single step's answer", "[fe][subcycle]") {
  // Every element has the same step, so all are at level 0 and the run is
  // the single-step loop's, up to the rounding of the kick weights.
  const HexMesh mesh = build_nested_block([] {
    NestedBlockSpec s = free_block_spec();
    s.half_width = s.fine_half_width;  // no shells
    s.depth = s.fine_depth;
    return s;
  }());
  FeOptions o;
  o.dampers = false;
  FeOptions s = o;
  s.subcycle_levels = 4;
  FeBody single(elastic_ti64(), o, mesh), multi(elastic_ti64(), s, mesh);
  shear_and_compress(single);
  shear_and_compress(multi);
  Stepper a(single), b(multi);
  for (int i = 0; i < 300; ++i) { a.step(); b.step(); }
  REQUIRE(multi.elements_per_level()[0] == multi.elements());
  double worst = 0, vmax = 0;
  for (std::size_t k = 0; k < multi.nodes(); ++k) {
    worst = std::max(worst, std::fabs(multi.vx[k] - single.vx[k]) + std::fabs(multi.vz[k] - single.vz[k]));
    vmax = std::max(vmax, std::fabs(single.vx[k]) + std::fabs(single.vz[k]));
  }
  INFO("largest velocity difference " << worst << " of " << vmax);
  CHECK(worst < 1e-9 * vmax);
}

TEST_CASE("Subcycling: a body restored from its archive continues with the same bits", "[fe][subcycle]") {
  // The levels, the per-node kick times and the levels' clocks are state: a
  // checkpoint taken between two full cycles (step 203 of cycles of 16) must
  // give the uninterrupted run, in a plastic shear of the nested block.
  const MaterialModel model = ti64_model();
  const FeOptions o = plastic_shear_options();
  const HexMesh mesh = build_nested_block(free_block_spec());
  auto start = [&] {
    FeBody f(model, o, mesh);
    for (std::size_t a = 0; a < f.nodes(); ++a) {
      f.vx[a] = 200 * std::sin(M_PI * f.z[a] / 250e-6);
      f.vz[a] = -120 * std::sin(M_PI * f.x[a] / 300e-6);
    }
    return f;
  };
  FeBody whole = start();
  Stepper w(whole);
  for (int i = 0; i < 203; ++i) w.step();
  StateArchive saved(StateArchive::Mode::save);
  whole.archive(saved);
  const Stepper at_save = w;
  for (int i = 0; i < 150; ++i) w.step();
  FeBody resumed = start();
  StateArchive load(StateArchive::Mode::load);
  load.f64 = saved.f64;
  load.u8 = saved.u8;
  load.i32 = saved.i32;
  load.i64 = saved.i64;
  resumed.archive(load);
  Stepper r(resumed, false);  // the loop's clock as it was at the save
  r.t = at_save.t, r.dt = at_save.dt, r.dt_prev = at_save.dt_prev, r.first = false;
  for (int i = 0; i < 150; ++i) r.step();
  CHECK(whole.elements_per_level()[1] > 0);
  CHECK(resumed.x == whole.x);
  CHECK(resumed.vx == whole.vx);
  CHECK(resumed.energy().hourglass == whole.energy().hourglass);
  CHECK(resumed.element_updates() == whole.element_updates());
}

TEST_CASE("Subcycling: the nested block gives the same bits on one thread and on two", "[fe][subcycle]") {
  // The kick runs as one parallel region: the hanging nodes' forces gathered
  // per master in the serial scatter's order, the guard, the levels due, the
  // hanging nodes' velocities. The dynamics must not see the thread count.
  const MaterialModel model = ti64_model();
  const FeOptions o = plastic_shear_options();
  const HexMesh mesh = build_nested_block(free_block_spec());
  REQUIRE(mesh.hanging.size() > 100);
  auto run = [&](int threads) {
    omp_set_num_threads(threads);
    FeBody f(model, o, mesh);
    for (std::size_t a = 0; a < f.nodes(); ++a) {
      f.vx[a] = 200 * std::sin(M_PI * f.z[a] / 250e-6);
      f.vz[a] = -120 * std::sin(M_PI * f.x[a] / 300e-6) * (1 + f.y[a] / 300e-6);
    }
    Stepper s(f);
    for (int i = 0; i < 150; ++i) s.step();
    omp_set_num_threads(1);
    CHECK(f.elements_per_level()[1] > 0);
    return std::vector<std::vector<double>>{f.x, f.vx, f.vy, f.vz, {f.energy().hourglass}};
  };
  const auto one = run(1), two = run(2);
  CHECK(one[0] == two[0]);
  CHECK(one[1] == two[1]);
  CHECK(one[2] == two[2]);
  CHECK(one[3] == two[3]);
  CHECK(one[4] == two[4]);
}
