// SPH particle-steps per second for a block of Ti-6Al-4V: the full update
// (corrected velocity gradient, JC + damage + Mie-Grueneisen, artificial
// viscosity and stress, ~57 neighbours). Not a test.
//   build/bench/bench_sph [--lattice-order] [--threads T] [--steps S] [edge_particles...]
//   (default edges 22 46 100: ~1e4, 1e5, 1e6; threads 1 and 2; steps 2e6 / particles, at least 5)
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

double run(int edge, int threads, int steps) {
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
    p.vx[i] = 20.0 * std::sin(2 * M_PI * p.z[i] / L);
    p.vz[i] = -10.0 * std::sin(2 * M_PI * p.x[i] / L);
  }
  s.initialize();
  for (int k = 0; k < 3; ++k) s.step();  // warm-up
  const auto t0 = std::chrono::steady_clock::now();
  for (int k = 0; k < steps; ++k) s.step();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return p.n_real * double(steps) / wall;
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
    else edges.push_back(std::atoi(arg.c_str()));
  }
  if (edges.empty()) edges = {22, 46, 100};
  std::printf("%10s %8s %22s %22s\n", "particles", "threads", "M particle-steps/s", "per thread");
  for (int e : edges)
    for (int t : thread_counts) {
      const int steps = fixed_steps > 0 ? fixed_steps : std::max(5, static_cast<int>(2e6 / (double(e) * e * e)));
      std::vector<double> r;
      for (int rep = 0; rep < 3; ++rep) r.push_back(run(e, t, steps));
      std::sort(r.begin(), r.end());
      std::printf("%10d %8d %22.3f %22.3f\n", e * e * e, t, r[1] / 1e6, r[1] / 1e6 / t);
      std::fflush(stdout);
    }
  return 0;
}
