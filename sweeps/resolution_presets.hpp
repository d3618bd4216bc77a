#pragma once
// Named resolutions for the fe and sph-fe tiers (model.params.resolution).
// A preset fills spacing_m, growth_ratio and wave_clearance; fields the spec
// gives win.
//   quick   20 um: the reference study's own spacing (its SPH particles of
//           3.5424e-11 kg are Ti-6Al-4V cubes of 20 um); the block only
//           keeps reflections out of each contact ("contact"), which at
//           30 deg 75 m/s changed no failed mass and the crater depth by
//           1.6 % against "run" for half the cost (docs/erosion-study.md,
//           "The block economy")
//   medium  10 um
//   fine     5 um: the spacing DESIGN.md estimates a converged exponent
//           needs; its convergence is not yet measured
#include <string>
#include <vector>

#include "api/case_spec.hpp"

namespace erosion {

struct ResolutionPreset {
  std::string name;
  double spacing_m;
  double growth_ratio;
  WaveClearance clearance;
};

const std::vector<ResolutionPreset>& resolution_presets();
const ResolutionPreset* find_resolution_preset(const std::string& name);

}  // namespace erosion
