#pragma once
// Johnson-Cook flow stress and failure strain at a material point, with the
// conventions of DESIGN.md: eps_dot* = eps_dot / eps_dot_0, ln term clipped at
// 0 below eps_dot_0, T* clipped to [0, 1], strength zero at melt.
#include <algorithm>
#include <cmath>

#include "materials/material_data.hpp"

namespace erosion {

inline double homologous_temperature(const ThermalData& t, double temperature_k) {
  const double ts = (temperature_k - t.room_temperature_k) /
                    (t.melt_temperature_k - t.room_temperature_k);
  return std::clamp(ts, 0.0, 1.0);
}

inline double jc_rate_factor(double coefficient, double strain_rate, double reference_rate) {
  const double ratio = strain_rate / reference_rate;
  return ratio > 1.0 ? 1.0 + coefficient * std::log(ratio) : 1.0;
}

// sigma_y [Pa] = (A + B eps_p^n)(1 + C ln eps_dot*)(1 - T*^m)
// n, m > 0 (the material reader's rule), so 0^n = 0^m = 0 without calling
// pow: virgin material at room temperature (most points of a target) skips both.
inline double jc_flow_stress(const JohnsonCookStrength& jc, const ThermalData& th,
                             double plastic_strain, double strain_rate, double temperature_k) {
  const double hardening = jc.A_pa + (plastic_strain > 0.0 ? jc.B_pa * std::pow(plastic_strain, jc.n) : 0.0);
  const double rate = jc_rate_factor(jc.C, strain_rate, jc.reference_strain_rate_s);
  const double ts = homologous_temperature(th, temperature_k);
  const double thermal = ts >= 1.0 ? 0.0 : ts > 0.0 ? 1.0 - std::pow(ts, jc.m) : 1.0;
  return hardening * rate * thermal;
}

// eps_f = (d1 + d2 exp(d3 s*))(1 + d4 ln eps_dot*)(1 + d5 T*), s* = p / sigma_eq.
inline double jc_failure_strain(const JohnsonCookDamage& d, const ThermalData& th,
                                double triaxiality, double strain_rate,
                                double reference_rate, double temperature_k) {
  const double stress_term = d.d1 + d.d2 * std::exp(d.d3 * triaxiality);
  const double rate = jc_rate_factor(d.d4, strain_rate, reference_rate);
  const double ts = homologous_temperature(th, temperature_k);
  return std::max(stress_term, 0.0) * rate * (1.0 + d.d5 * ts);
}

}  // namespace erosion
