#pragma once
// What one case returns. Quantities a tier cannot give are NaN (written as
// null), never invented.
#include <limits>
#include <string>
#include <vector>

namespace erosion {

constexpr double kNotComputed = std::numeric_limits<double>::quiet_NaN();

enum class CaseStatus { ok, failed, unstable };
const char* status_name(CaseStatus s);
bool status_from_name(const std::string& name, CaseStatus& out);

struct ImpactResult {
  double contact_duration_s = kNotComputed;
  double peak_force_n = kNotComputed;
  double rebound_speed_m_s = kNotComputed;
  double rebound_angle_deg = kNotComputed;  // from the surface, positive = leaving
  double crater_depth_m = kNotComputed;
  double crater_length_m = kNotComputed;
  double displaced_volume_m3 = kNotComputed;
  double max_indentation_m = kNotComputed;  // deepest sphere bottom below the original surface
  double mass_loss_kg = 0;                  // target mass removed by this impact
  double offset_x_m = 0, offset_y_m = 0;    // aim point on the surface
};

struct CaseResult {
  CaseStatus status = CaseStatus::ok;
  std::string diagnostics;                     // why it failed / went unstable; notes
  std::vector<ImpactResult> impacts;
  std::vector<double> cumulative_mass_loss_kg;  // after each impact
  double impacting_mass_per_impact_kg = 0;
  double crater_depth_m = kNotComputed;          // deepest point after all impacts
  double wall_time_s = 0;
  long long steps = 0;                           // integrator steps, all impacts
  // Discretised tiers only (NaN / empty otherwise).
  std::vector<double> cumulative_detached_mass_kg;  // intact material cut off from the target
  double energy_balance_error = kNotComputed;      // |sum - initial| / initial kinetic energy, worst over the run
  double energy_transfer_error = kNotComputed;     // (target's gain - spheres' loss) / spheres' loss, at the end
  double hourglass_energy_ratio = kNotComputed;    // FE hourglass dissipation / FE internal energy, at the end
  long long particles = 0, elements = 0;
};

}  // namespace erosion
