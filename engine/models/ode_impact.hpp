#pragma once
// Single-particle ODE tier: a rigid sphere ploughing a rigid-plastic
// half-space (Hutchings, Winter & Field 1976 geometry). The target resists
// with a flow pressure P normal to the sphere surface on the part of the
// submerged cap that moves into material (n . v > 0):
//   F = -P * integral(n dA) over {z < 0, n . v > 0},  dV/dt = integral(v . n dA)
// so F . v = -P dV/dt (the work goes into the displaced volume V). P follows
// the Johnson-Cook law at Tabor's representative strain and strain rate:
//   P = c_T sigma_JC(k a/R, k |v|/a, T_r),  c_T = 3, k = 0.2 (Tabor 1951)
// with a the contact radius. Heating, elastic recovery and pile-up are left
// out (rigid-plastic). Integrated by CVODE; events: the sphere leaves the
// surface, or stops.
#include <string>

#include "api/case_result.hpp"
#include "api/case_spec.hpp"

namespace erosion {

struct OdeImpactOutcome {
  bool ok = false;
  std::string diagnostics;
  ImpactResult impact;              // mass_loss_kg is left 0 here
  double max_contact_radius_m = 0;
  double crater_x_min_m = 0, crater_x_max_m = 0;  // contact footprint along x, first contact at x = 0
  long steps = 0;
  bool stopped_in_target = false;   // true: came to rest (no rebound)
};

OdeImpactOutcome simulate_ode_impact(const MaterialData& target, const ErodentSpec& erodent,
                                     const OdeParams& params, double speed_m_s, double angle_deg);

// Hutchings (1981) critical-strain removal rule, applied to the displaced
// volume V_d of one impact: material fails after N_f = (eps_c / d_eps)^2
// impacts, so each impact removes on average
//   dm = alpha rho_t V_d (d_eps / eps_c)^2   (capped at alpha rho_t V_d),
// d_eps = k a_max / R (Tabor), eps_c the Johnson-Cook failure strain at the
// lip's triaxiality and the representative strain rate k V / a_max.
// At normal incidence with constant P this is E = 0.033 alpha rho sigma^0.5
// V^3 / (eps_c^2 P^1.5) (Hutchings, Wear 70 (1981) 269-281).
double hutchings_removed_mass_kg(const MaterialData& target, const ErodentSpec& erodent,
                                 const OdeParams& params, double speed_m_s,
                                 double displaced_volume_m3, double max_contact_radius_m);

}  // namespace erosion
