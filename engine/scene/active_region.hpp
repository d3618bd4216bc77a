#pragma once
// The active region of a case with many impacts (issue 22): each impact
// integrates only a box around its own crater, through the whole depth; the
// rest of the target is held as it is, at rest with its stress, while the
// box moves. The box is the zone one impact needs (the ODE crater, its lip
// and one contact radius: scene/scene_plan.hpp) grown by a margin of
// `margin_radii` ODE contact radii on each side. Its cut faces are held:
// what a contact sends past them is reflected back into the box and taken
// out by the settling after the impact. The economy it buys and what it
// changes are measured against the whole patch (docs/speed-accuracy/active-region.md).
#include <cstddef>
#include <cstdint>
#include <vector>

#include "scene/scene_plan.hpp"

namespace erosion {

struct RegionBox {
  double x0 = 0, x1 = 0, y0 = 0, y1 = 0;  // [m]; all depths
  bool contains(double x, double y) const { return x >= x0 && x <= x1 && y >= y0 && y <= y1; }
};

// The box of the impact aimed at (aim_x, aim_y).
RegionBox active_region_box(const ScenePlan& plan, double aim_x, double aim_y, double margin_radii);

// 1 for each of the n points outside the box (held), 0 inside.
std::vector<std::uint8_t> held_outside(const RegionBox& box, const double* x, const double* y, std::size_t n);

}  // namespace erosion
