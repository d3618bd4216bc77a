#include "sph/lattice.hpp"

#include <cmath>

namespace erosion::sph {

std::size_t fill_box(Particles& p, const MaterialModel& model, double s, const Box& b, double z_fixed) {
  const long nx = std::lround((b.x1 - b.x0) / s), ny = std::lround((b.y1 - b.y0) / s),
             nz = std::lround((b.z1 - b.z0) / s);
  const std::size_t start = p.n_real, added = static_cast<std::size_t>(nx * ny * nz);
  p.resize(start + added);
  p.n_real = start + added;
  std::size_t i = start;
  for (long k = 0; k < nz; ++k)
    for (long j = 0; j < ny; ++j)
      for (long l = 0; l < nx; ++l, ++i) {
        p.x[i] = p.x0[i] = b.x0 + (l + 0.5) * s;
        p.y[i] = p.y0[i] = b.y0 + (j + 0.5) * s;
        p.z[i] = p.z0[i] = b.z0 + (k + 0.5) * s;
        p.vx[i] = p.vy[i] = p.vz[i] = 0;
        p.mass[i] = model.rho0 * s * s * s;
        p.fixed[i] = p.z[i] < z_fixed ? kFixAll : 0;
        p.top[i] = k == nz - 1;
        p.origin[i] = static_cast<std::int32_t>(i);
      }
  return added;
}

}  // namespace erosion::sph
