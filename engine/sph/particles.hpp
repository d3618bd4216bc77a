#pragma once
// SPH particles as structure-of-arrays. Real particles occupy [0, n_real);
// mirror ghosts of the symmetry plane y = 0 follow in [n_real, size()) and are
// refreshed from their sources every step (they are never integrated).
#include <cstdint>
#include <vector>

#include "core/state_archive.hpp"
#include "materials/material_points.hpp"

namespace erosion::sph {

constexpr std::uint8_t kFixX = 1, kFixY = 2, kFixZ = 4, kFixAll = 7;
constexpr std::uint8_t kTied = 8;  // with kFixAll: tied to the mesh (coupling/tie.hpp), its velocity is its nodes'
// Held outside the active region (SphBody::set_held; the case driver holds
// only particles attached to the target, never debris): not moved, its state
// kept as it is; its neighbours see it at rest with its stress.
constexpr std::uint8_t kHeld = 16;

struct Particles {
  std::vector<double> x, y, z;
  std::vector<double> vx, vy, vz;       // half-step velocities
  std::vector<double> ax, ay, az;       // accelerations
  std::vector<double> mass;
  std::vector<std::uint8_t> fixed;      // per-axis mask (kFixX|kFixY|kFixZ): those velocity components are prescribed
                                        // (kept at their value: 0 for a held layer, v for a piston)
  std::vector<std::uint8_t> top;        // 1: started in the surface layer (crater depth)
  std::vector<std::int32_t> origin;     // index at creation (outputs follow particles through re-sorts)
  std::vector<double> x0, y0, z0;       // creation position
  // Per-step kernel quantities.
  std::vector<double> P;                // 9 per particle: sigma C (stress times gradient correction)
  std::vector<double> R;                // 6 per particle: artificial stress (Gray et al. 2001)
  std::vector<double> L;                // 9 per particle: corrected velocity gradient
  std::vector<double> sound_speed;
  MaterialPoints mat;
  std::vector<std::int32_t> ghost_source;  // for ghosts: the real particle mirrored
  std::size_t n_real = 0;

  std::size_t size() const { return x.size(); }
  void resize(std::size_t n);  // real + ghosts
  // Real particle k takes the state of particle order[k] (ghosts are rebuilt
  // after); the scratch buffers keep their capacity between calls.
  void permute(const std::int32_t* order, std::vector<double>& scratch, std::vector<std::uint8_t>& scratch8,
               std::vector<std::int32_t>& scratch32);
  void archive(StateArchive& a) {  // every array, ghosts included (a checkpoint)
    std::vector<double>* v[] = {&x, &y, &z, &vx, &vy, &vz, &ax, &ay, &az, &mass, &x0, &y0, &z0, &P, &R, &L, &sound_speed};
    const char* names[] = {"x", "y", "z", "vx", "vy", "vz", "ax", "ay", "az", "mass", "x0", "y0", "z0", "P", "R", "L",
                           "sound_speed"};
    for (int k = 0; k < 17; ++k) a.field(names[k], *v[k]);
    a.field("fixed", fixed);
    a.field("top", top);
    a.field("origin", origin);
    a.field("ghost_source", ghost_source);
    a.field("n_real", n_real);
    mat.archive(a, "mat_");
  }
};

}  // namespace erosion::sph
