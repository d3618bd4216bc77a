#include "sweeps/resolution_presets.hpp"

namespace erosion {

const std::vector<ResolutionPreset>& resolution_presets() {
  static const std::vector<ResolutionPreset> presets = {
      // Growth 1.5 in an 18.7 mm block went unstable (energy error 10 % at
      // 2.3 us, 90 deg 75 m/s); 1.3 stays within 0.2 %.
      {"quick", 20e-6, 1.3, WaveClearance::contact},
      {"medium", 10e-6, 1.3, WaveClearance::run},
      {"fine", 5e-6, 1.3, WaveClearance::run},
  };
  return presets;
}

const ResolutionPreset* find_resolution_preset(const std::string& name) {
  for (const auto& p : resolution_presets())
    if (p.name == name) return &p;
  return nullptr;
}

}  // namespace erosion
