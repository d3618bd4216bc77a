// Hex8 element-steps per second for a block of Ti-6Al-4V: the full element
// update (volume gradient, strain rate, Johnson-Cook + damage +
// Mie-Grueneisen, bulk viscosity, viscous hourglass, element step) plus the
// node gather, kick and drift. Not a test.
//   build/bench/bench_fe [--threads T] [--plastic] [edge_elements...]
//   (default edges 22 46 100: ~1e4, 1e5, 1e6; threads 1 and 2; both states, or the plastic one only)
//   The last column: the share of the elements that have yielded by the end.
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "fe/fe_body.hpp"
#include "sweeps/material_json.hpp"

using namespace erosion;
using namespace erosion::fe;

namespace {

struct Rate {
  double per_s, yielded;  // element-steps/s; share of elements with plastic strain > 0 at the end
};

Rate run(int edge, int threads, int steps, bool plastic) {
  omp_set_num_threads(threads);
  const MaterialModel model =
      MaterialModel::from(load_material_file(std::string(EROSION_SOURCE_DIR) + "/cases/materials/ti6al4v.json"));
  GradedBlockSpec g;
  const double e = 5e-6, L = edge * e;
  g.half_width = g.fine_half_width = 0.5 * L;
  g.depth = g.fine_depth = L;
  g.fine_size = e;
  g.growth = 1.0;
  g.half_model = false;
  FeBody b(model, FeOptions{}, build_graded_block(g));
  // A shear-and-compression velocity field: strong enough to yield the block
  // (the standing shear wave's stress, about rho c_s v, must pass A_JC / sqrt(3) = 500 MPa: v > 37 m/s), or gentle.
  const double amp = plastic ? 60.0 : 0.2;
  for (std::size_t a = 0; a < b.nodes(); ++a) {
    b.vx[a] = amp * std::sin(2 * M_PI * b.z[a] / L);
    b.vz[a] = -0.5 * amp * std::sin(2 * M_PI * b.x[a] / L);
  }
  double dt = b.stable_dt();
  b.compute_forces(0.0, 0.0);
  auto step = [&] {
    b.kick(dt);
    b.drift(dt);
    b.compute_forces(dt, 0.0);
    dt = b.stable_dt();
  };
  for (int k = 0; k < 30; ++k) step();  // warm-up: the shear stress builds up to yield
  const auto t0 = std::chrono::steady_clock::now();
  for (int k = 0; k < steps; ++k) step();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::size_t yielded = 0;
  for (double ep : b.mat.plastic_strain) yielded += ep > 0.0;
  return {b.elements() * double(steps) / wall, double(yielded) / double(b.elements())};
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<int> edges, thread_counts = {1, 2};
  std::vector<bool> states = {false, true};
  for (int a = 1; a < argc; ++a) {
    const std::string arg = argv[a];
    if (arg == "--threads" && a + 1 < argc) thread_counts = {std::atoi(argv[++a])};
    else if (arg == "--plastic") states = {true};
    else edges.push_back(std::atoi(arg.c_str()));
  }
  if (edges.empty()) edges = {22, 46, 100};
  std::printf("%10s %8s %8s %22s %22s %10s\n", "elements", "state", "threads", "M element-steps/s", "per thread",
              "yielded");
  for (int e : edges)
    for (bool plastic : states)
      for (int t : thread_counts) {
        const int steps = std::max(5, static_cast<int>(4e6 / (double(e) * e * e)));
        std::vector<Rate> r;
        for (int rep = 0; rep < 3; ++rep) r.push_back(run(e, t, steps, plastic));
        std::sort(r.begin(), r.end(), [](const Rate& a, const Rate& b) { return a.per_s < b.per_s; });
        std::printf("%10d %8s %8d %22.3f %22.3f %9.1f%%\n", e * e * e, plastic ? "plastic" : "elastic", t,
                    r[1].per_s / 1e6, r[1].per_s / 1e6 / t, 100.0 * r[1].yielded);
      }
  return 0;
}
