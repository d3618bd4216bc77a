#include "scene/impact_pattern.hpp"

#include <cmath>
#include <stdexcept>

#include "core/splitmix.hpp"

namespace erosion {

std::vector<std::pair<double, double>> impact_offsets(const ImpactSpec& impacts, double patch_side_m) {
  std::vector<std::pair<double, double>> out(impacts.count, {0.0, 0.0});
  std::uint64_t state = impacts.seed;
  switch (impacts.pattern) {
    case ImpactPattern::same_point: break;
    case ImpactPattern::footprint:
      for (auto& p : out) {
        const double r = impacts.footprint_radius_m * std::sqrt(unit_uniform(state));
        const double phi = 2.0 * M_PI * unit_uniform(state);
        p = {r * std::cos(phi), r * std::sin(phi)};
      }
      break;
    case ImpactPattern::patch: {
      const double side = impacts.patch_side_m > 0 ? impacts.patch_side_m : patch_side_m;
      if (!(side > 0)) throw std::invalid_argument("impact_offsets: a patch needs its side");
      for (auto& p : out) {
        const double x = side * (unit_uniform(state) - 0.5);
        p = {x, side * (unit_uniform(state) - 0.5)};
      }
      break;
    }
  }
  return out;
}

}  // namespace erosion
