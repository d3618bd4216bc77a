#include "scene/active_region.hpp"

namespace erosion {

RegionBox active_region_box(const ScenePlan& plan, double aim_x, double aim_y, double margin_radii) {
  const double grow = margin_radii * plan.ode_contact_radius_m;
  const double cx = aim_x + plan.crater_centre_x_m;
  const double hx = plan.impact_half_width_x_m + grow, hy = plan.impact_half_width_y_m + grow;
  return {cx - hx, cx + hx, aim_y - hy, aim_y + hy};
}

std::vector<std::uint8_t> held_outside(const RegionBox& box, const double* x, const double* y, std::size_t n) {
  std::vector<std::uint8_t> held(n);
  for (std::size_t i = 0; i < n; ++i) held[i] = box.contains(x[i], y[i]) ? 0 : 1;
  return held;
}

}  // namespace erosion
