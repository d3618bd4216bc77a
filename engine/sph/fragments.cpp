#include "sph/fragments.hpp"

#include <algorithm>
#include <numeric>

namespace erosion::sph {

Clusters find_clusters(const double* x, const double* y, const double* z, const double* mass,
                       const std::uint8_t* failed, std::size_t n, const NeighbourList& list, double bond) {
  std::vector<std::int32_t> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](std::int32_t a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  };
  const double bond2 = bond * bond;
  const std::int32_t* nb = list.index();
  for (std::size_t i = 0; i < n; ++i) {
    if (failed[i]) continue;
    for (std::size_t k = list.begin(i); k < list.end(i); ++k) {
      const std::int32_t j = nb[k];
      if (static_cast<std::size_t>(j) >= n || failed[j]) continue;
      const double dx = x[j] - x[i], dy = y[j] - y[i], dz = z[j] - z[i];
      if (dx * dx + dy * dy + dz * dz >= bond2) continue;
      const std::int32_t a = find(static_cast<std::int32_t>(i)), b = find(j);
      if (a != b) parent[std::max(a, b)] = std::min(a, b);
    }
  }
  std::vector<double> cluster_mass(n, 0.0);
  for (std::size_t i = 0; i < n; ++i)
    if (!failed[i]) cluster_mass[find(static_cast<std::int32_t>(i))] += mass[i];
  Clusters c;
  c.on_target.assign(n, 0);
  if (n == 0) return c;
  const std::int32_t target =
      static_cast<std::int32_t>(std::max_element(cluster_mass.begin(), cluster_mass.end()) - cluster_mass.begin());
  c.target_mass = cluster_mass[target];
  for (std::size_t i = 0; i < n; ++i) {
    if (failed[i]) continue;
    const std::int32_t r = find(static_cast<std::int32_t>(i));
    c.on_target[i] = r == target;
    if (r != target) c.fragment_mass += mass[i];
    if (r == static_cast<std::int32_t>(i) && r != target && cluster_mass[r] > 0) {  // a root off the target
      ++c.fragments;
      c.largest_fragment_mass = std::max(c.largest_fragment_mass, cluster_mass[r]);
    }
  }
  return c;
}

}  // namespace erosion::sph
