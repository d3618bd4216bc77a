#pragma once
// What one case returns. Quantities a tier cannot give are NaN (written as
// null), never invented.
#include <limits>
#include <string>
#include <vector>

#include "core/phase_times.hpp"

namespace erosion {

constexpr double kNotComputed = std::numeric_limits<double>::quiet_NaN();
// Above this share of the mesh's internal energy in hourglass control a case says so.
constexpr double kHourglassWarningRatio = 0.10;

enum class CaseStatus { ok, failed, unstable };
const char* status_name(CaseStatus s);
bool status_from_name(const std::string& name, CaseStatus& out);

struct ImpactResult {
  double contact_start_s = kNotComputed;     // time of first contact in the run
  double contact_duration_s = kNotComputed;
  double peak_force_n = kNotComputed;
  double rebound_speed_m_s = kNotComputed;
  double rebound_angle_deg = kNotComputed;  // from the surface, positive = leaving
  double crater_depth_m = kNotComputed;
  double crater_length_m = kNotComputed;
  double displaced_volume_m3 = kNotComputed;
  double max_indentation_m = kNotComputed;  // deepest sphere bottom below the original surface
  double mass_loss_kg = 0;                  // target mass failed (eroded) by this impact
  double fragments = 0;                     // pieces of intact material off the target after it (discretised tiers)
  double offset_x_m = 0, offset_y_m = 0;    // aim point on the surface
};

// Energies through a run [J], for the whole target (a half model's doubled).
struct EnergyHistory {
  std::vector<double> time_s, kinetic_spheres, kinetic_target, internal, contact, viscous, hourglass, boundary,
      eroded, settling, total;
};

// The geometry a discretised case ran on (planned or given).
struct SceneSize {
  double zone_half_width_x_m = kNotComputed, zone_half_width_y_m = kNotComputed, zone_depth_m = kNotComputed;
  double block_half_width_m = kNotComputed, block_depth_m = kNotComputed;
  double spacing_m = kNotComputed;
};

struct CaseResult {
  CaseStatus status = CaseStatus::ok;
  std::string diagnostics;                     // why it failed / went unstable; notes
  std::vector<ImpactResult> impacts;
  std::vector<double> cumulative_mass_loss_kg;  // after each impact
  double impacting_mass_per_impact_kg = 0;
  double crater_depth_m = kNotComputed;          // deepest point after all impacts
  // The plastic field at the end (discretised tiers): the surface's highest
  // point above z = 0, its volume above and below z = 0, and the volume of
  // material past a plastic strain of 0.3 (scene/case_outputs.hpp).
  double lip_height_m = kNotComputed, pile_up_volume_m3 = kNotComputed, crater_volume_m3 = kNotComputed;
  double plastic_volume_m3 = kNotComputed;
  double wall_time_s = 0;
  long long steps = 0;                           // integrator steps, all impacts
  PhaseTimes phase_times;                        // discretised tiers: wall time per phase of the step (core/phase_times.hpp)
  // Discretised tiers only (NaN / empty otherwise).
  std::vector<double> cumulative_detached_mass_kg;  // intact material cut off from the target
  double loss_quantum_kg = kNotComputed;           // the mass of one particle or element of the spacing (whole target)
  double energy_balance_error = kNotComputed;      // |sum - initial| / initial kinetic energy, worst over the run
  double energy_transfer_error = kNotComputed;     // (target's gain - spheres' loss) / spheres' loss, at the end
  double hourglass_energy_ratio = kNotComputed;    // FE hourglass dissipation at the end / peak FE internal energy
  long long particles = 0, elements = 0;
  SceneSize scene;
  // At the end of the run: the surface height along the track (y = 0; z < 0
  // below the original surface) and sigma_x along the vertical under the
  // deepest point of the crater (tension positive).
  std::vector<double> crater_profile_x_m, crater_profile_z_m;
  std::vector<double> residual_depth_m, residual_sigma_x_pa;
  EnergyHistory energy;
};

}  // namespace erosion
