#include "sph/particles.hpp"

#include "core/permute.hpp"

namespace erosion::sph {

void Particles::resize(std::size_t n) {
  for (auto* v : {&x, &y, &z, &vx, &vy, &vz, &ax, &ay, &az, &mass, &x0, &y0, &z0, &sound_speed}) v->resize(n, 0.0);
  fixed.resize(n, 0);
  top.resize(n, 0);
  origin.resize(n, -1);
  ghost_source.resize(n, -1);
  P.resize(9 * n, 0.0);
  R.resize(6 * n, 0.0);
  L.resize(9 * n, 0.0);
}

void Particles::permute(const std::int32_t* order, std::vector<double>& scratch, std::vector<std::uint8_t>& scratch8,
                        std::vector<std::int32_t>& scratch32) {
  const std::size_t n = n_real;
  for (auto* v : {&x, &y, &z, &vx, &vy, &vz, &ax, &ay, &az, &mass, &x0, &y0, &z0, &sound_speed})
    permute_records(*v, order, n, 1, scratch);
  permute_records(P, order, n, 9, scratch);
  permute_records(R, order, n, 6, scratch);
  permute_records(L, order, n, 9, scratch);
  permute_records(fixed, order, n, 1, scratch8);
  permute_records(top, order, n, 1, scratch8);
  permute_records(origin, order, n, 1, scratch32);
  mat.permute(order, n, scratch, scratch8);
}

}  // namespace erosion::sph
