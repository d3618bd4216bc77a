// SPH particle-steps per second for a block of Ti-6Al-4V: the full update
// (corrected velocity gradient, JC + damage + Mie-Grueneisen, artificial
// viscosity and stress, ~57 neighbours) in a block sheared to yield. Not a test.
//   build/bench/bench_sph [--lattice-order] [--threads T] [--steps S] [--amplitude A] [edge_particles...]
//   (default edges 22 46 100: ~1e4, 1e5, 1e6; threads 1 and 2; steps 2e6 / particles, at least 5;
//   velocity amplitudes x A, default 3). The last column: the share of the particles that have yielded
//   by the end. At A = 1 (20 m/s) the standing shear wave's stress stays below the yield stress
//   (about rho c_s v = 270 MPa against A_JC / sqrt(3) = 500 MPa) and nothing yields; at A = 3, after
//   30 untimed steps, the timed steps run the plastic return mapping in part of the block.
// --lattice-order keeps the particles in their creation order (no reorder by cell).
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "sweeps/material_json.hpp"
#include "sph/lattice.hpp"
#include "integrate/explicit_loop.hpp"
#include "sph/sph_body.hpp"

using namespace erosion;
using namespace erosion::sph;

namespace {

bool resort = true;
double amplitude = 3.0;

struct Rate {
  double per_s, yielded;  // particle-steps/s; share of particles with plastic strain > 0 at the end
};

Rate run(int edge, int threads, int steps) {
  omp_set_num_threads(threads);
  const MaterialData mat = load_material_file(std::string(EROSION_SOURCE_DIR) + "/cases/materials/ti6al4v.json");
  const MaterialModel model = MaterialModel::from(mat);
  SphOptions o;
  o.spacing = 5e-6;
  o.resort_by_cell = resort;
  SphBody body(model, o);
  ExplicitLoop s(model, LoopBodies{&body, nullptr, nullptr}, LoopOptions{});
  const double L = edge * o.spacing;
  fill_box(body.particles(), model, o.spacing, {0, L, 0, L, -L, 0});
  Particles& p = body.particles();
  // A shear-and-compression velocity field strong enough to yield the block.
  for (std::size_t i = 0; i < p.n_real; ++i) {
    p.vx[i] = amplitude * 20.0 * std::sin(2 * M_PI * p.z[i] / L);
    p.vz[i] = -amplitude * 10.0 * std::sin(2 * M_PI * p.x[i] / L);
  }
  s.initialize();
  for (int k = 0; k < 30; ++k) s.step();  // warm-up: the shear stress builds up to yield
  const auto t0 = std::chrono::steady_clock::now();
  for (int k = 0; k < steps; ++k) s.step();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::size_t yielded = 0;
  for (std::size_t i = 0; i < p.n_real; ++i) yielded += p.mat.plastic_strain[i] > 0.0;
  return {p.n_real * double(steps) / wall, double(yielded) / double(p.n_real)};
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<int> edges, thread_counts = {1, 2};
  int fixed_steps = 0;
  for (int a = 1; a < argc; ++a) {
    const std::string arg = argv[a];
    if (arg == "--lattice-order") resort = false;
    else if (arg == "--threads" && a + 1 < argc) thread_counts = {std::atoi(argv[++a])};
    else if (arg == "--steps" && a + 1 < argc) fixed_steps = std::atoi(argv[++a]);
    else if (arg == "--amplitude" && a + 1 < argc) amplitude = std::atof(argv[++a]);
    else edges.push_back(std::atoi(arg.c_str()));
  }
  if (edges.empty()) edges = {22, 46, 100};
  std::printf("%10s %8s %22s %22s %10s\n", "particles", "threads", "M particle-steps/s", "per thread", "yielded");
  for (int e : edges)
    for (int t : thread_counts) {
      const int steps = fixed_steps > 0 ? fixed_steps : std::max(5, static_cast<int>(2e6 / (double(e) * e * e)));
      std::vector<Rate> r;
      for (int rep = 0; rep < 3; ++rep) r.push_back(run(e, t, steps));
      std::sort(r.begin(), r.end(), [](const Rate& a, const Rate& b) { return a.per_s < b.per_s; });
      std::printf("%10d %8d %22.3f %22.3f %9.1f%%\n", e * e * e, t, r[1].per_s / 1e6, r[1].per_s / 1e6 / t,
                  100.0 * r[1].yielded);
      std::fflush(stdout);
    }
  return 0;
}
