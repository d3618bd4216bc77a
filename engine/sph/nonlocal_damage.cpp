#include "sph/nonlocal_damage.hpp"

namespace erosion::sph {

void NonlocalDamage::rebuild(const Particles& p, const NeighbourList& particle_list, double skin) {
  const double reach = radius_ + skin;
  if (particle_list.radius() >= reach) {
    list_ = &particle_list;
    return;
  }
  own_.build(p.x.data(), p.y.data(), p.z.data(), p.size(), p.n_real, reach);
  list_ = &own_;
}

double* NonlocalDamage::local_increments(std::size_t n_real) {
  if (local_.size() < n_real) local_.resize(n_real);
  return local_.data();
}

std::size_t NonlocalDamage::apply(Particles& p) {
  const std::size_t n = p.n_real;
  MaterialPoints& m = p.mat;
  const std::int32_t* nb = list_->index();
  const double R2 = radius_ * radius_;
  // A ghost stands for its mirrored source: same increment, volume, state.
  auto source = [&](std::int32_t j) -> std::size_t {
    return static_cast<std::size_t>(j) < n ? static_cast<std::size_t>(j)
                                            : static_cast<std::size_t>(p.ghost_source[j]);
  };
  auto dist2 = [&](std::size_t i, std::int32_t j) {
    const double dx = p.x[j] - p.x[i], dy = p.y[j] - p.y[i], dz = p.z[j] - p.z[i];
    return dx * dx + dy * dy + dz * dz;
  };
  active_.clear();
  for (std::size_t i = 0; i < n; ++i)
    if (local_[i] > 0.0 && !m.failed[i]) active_.push_back(static_cast<std::int32_t>(i));
  if (active_.empty()) return 0;

  // Everyone within R of a damaging particle receives a share. Each real
  // partner of a ghost within R of i has i's ghost within R (mirror symmetry).
  receives_.assign(n, 0);
  const std::int64_t n_active = static_cast<std::int64_t>(active_.size());
#pragma omp parallel for schedule(static)
  for (std::int64_t a = 0; a < n_active; ++a) {
    const std::size_t i = static_cast<std::size_t>(active_[a]);
#pragma omp atomic write
    receives_[i] = 1;
    for (std::size_t k = list_->begin(i); k < list_->end(i); ++k)
      if (dist2(i, nb[k]) < R2) {
        const std::size_t s = source(nb[k]);
#pragma omp atomic write
        receives_[s] = 1;
      }
  }
  receivers_.clear();
  for (std::size_t i = 0; i < n; ++i)
    if (receives_[i] && !m.failed[i]) receivers_.push_back(static_cast<std::int32_t>(i));
  if (averaged_.size() < n) averaged_.resize(n);

  const std::int64_t n_recv = static_cast<std::int64_t>(receivers_.size());
#pragma omp parallel for schedule(static)
  for (std::int64_t r = 0; r < n_recv; ++r) {
    const std::size_t i = static_cast<std::size_t>(receivers_[r]);
    const double vi = p.mass[i] / m.density[i];
    double num = vi * local_[i], den = vi;
    for (std::size_t k = list_->begin(i); k < list_->end(i); ++k) {
      const std::size_t s = source(nb[k]);
      if (m.failed[s]) continue;
      const double q = dist2(i, nb[k]) / R2;
      if (q >= 1.0) continue;
      const double w = (1.0 - q) * (1.0 - q) * p.mass[s] / m.density[s];
      num += w * local_[s];
      den += w;
    }
    averaged_[i] = num / den;
  }

  std::size_t failures = 0;
  for (std::int64_t r = 0; r < n_recv; ++r) {
    const std::size_t i = static_cast<std::size_t>(receivers_[r]);
    m.damage[i] += averaged_[i];
    if (m.damage[i] >= 1.0) {
      m.failed[i] = 1;
      m.sxx[i] = m.syy[i] = m.szz[i] = m.sxy[i] = m.syz[i] = m.szx[i] = 0.0;
      ++failures;
    }
  }
  return failures;
}

}  // namespace erosion::sph
