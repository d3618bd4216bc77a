#pragma once
// Material-point state as structure-of-arrays, shared by SPH particles and
// hex8 elements: the kernels update millions of points without indirection.
// Stress is stored as its deviator s (xx, yy, zz, xy, yz, zx) and the
// pressure p (positive in compression): sigma = s - p I.
#include <cstdint>
#include <string>
#include <vector>

#include "core/state_archive.hpp"

namespace erosion {

struct MaterialModel;

struct MaterialPoints {
  std::vector<double> sxx, syy, szz, sxy, syz, szx;  // deviatoric Cauchy stress [Pa]
  std::vector<double> pressure;                      // [Pa], > 0 in compression
  std::vector<double> plastic_strain;                // equivalent plastic strain [-]
  std::vector<double> plastic_strain_rate;           // [1/s], of the last step
  std::vector<double> damage;                        // Johnson-Cook D (crack band: the initiation measure omega) [-]
  std::vector<double> softening;                     // crack band: D after initiation [-]
  std::vector<double> length;                        // crack band: characteristic length L [m]
  std::vector<double> temperature;                   // [K]
  std::vector<double> energy;                        // specific internal energy [J/kg]
  std::vector<double> density;                       // [kg/m^3]
  std::vector<std::uint8_t> failed;                  // 1 once D >= 1

  std::size_t size() const { return density.size(); }
  // n points at rest: zero stress, reference density, room temperature.
  void reset(std::size_t n, const MaterialModel& model);
  // Grows or shrinks to n points keeping the first ones (new points at rest).
  void resize(std::size_t n, const MaterialModel& model);
  double von_mises(std::size_t i) const;
  // Point k takes the state of point order[k], for k < n (see core/permute.hpp).
  void permute(const std::int32_t* order, std::size_t n, std::vector<double>& scratch,
               std::vector<std::uint8_t>& scratch8);
  // Every array above, under `prefix` (a checkpoint).
  void archive(StateArchive& a, const std::string& prefix) {
    std::vector<double>* v[] = {&sxx, &syy, &szz, &sxy, &syz, &szx, &pressure, &plastic_strain,
                                &plastic_strain_rate, &damage, &softening, &length, &temperature, &energy, &density};
    const char* names[] = {"sxx", "syy", "szz", "sxy", "syz", "szx", "pressure", "plastic_strain",
                           "plastic_strain_rate", "damage", "softening", "length", "temperature", "energy", "density"};
    for (int k = 0; k < 15; ++k) a.field(prefix + names[k], *v[k]);
    a.field(prefix + "failed", failed);
  }
};

}  // namespace erosion
