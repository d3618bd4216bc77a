#pragma once
// Aim points of the impacts on the surface: all at the origin, uniform over a
// disc (footprint) or over a square patch centred on the origin (patch), from
// a seeded, platform-independent generator, so that the same seed gives the
// same points everywhere.
#include <cstdint>
#include <utility>
#include <vector>

#include "api/case_spec.hpp"

namespace erosion {

// patch_side_m: the side of a patch (the planned one when the spec leaves it at 0).
std::vector<std::pair<double, double>> impact_offsets(const ImpactSpec& impacts, double patch_side_m = 0);

}  // namespace erosion
