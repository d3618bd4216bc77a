#pragma once
// Material parameters as named structs, filled from cases/materials/*.json.
// SI units throughout. Each block is one piece of physics (elasticity,
// strength, damage, EOS, heating, analytical erosion constants).
#include <string>

namespace erosion {

struct ElasticData {
  double shear_modulus_pa = 0;  // G: deviatoric response
  double poisson_ratio = 0;     // nu: with G gives E and the elastic bulk modulus
  double youngs_modulus_pa() const { return 2.0 * shear_modulus_pa * (1.0 + poisson_ratio); }
};

// Johnson & Cook (1983) flow stress: (A + B eps^n)(1 + C ln eps_dot*)(1 - T*^m).
struct JohnsonCookStrength {
  double A_pa = 0, B_pa = 0, n = 1, C = 0, m = 1;
  double reference_strain_rate_s = 1.0;  // eps_dot_0 [1/s]
};

// Johnson & Cook (1985) failure strain: (d1 + d2 exp(d3 s*))(1 + d4 ln eps_dot*)(1 + d5 T*),
// s* = p / sigma_eq with p positive in compression (see DESIGN.md).
struct JohnsonCookDamage {
  double d1 = 0, d2 = 0, d3 = 0, d4 = 0, d5 = 0;
};

// Mie-Grueneisen EOS with a linear us-up Hugoniot.
struct GruneisenEos {
  double C0_m_s = 0, S = 0, gamma0 = 0;
};

struct ThermalData {
  double melt_temperature_k = 0;
  double room_temperature_k = 293.0;
  double specific_heat_j_kg_k = 0;
  double taylor_quinney = 0.9;  // fraction of plastic work turned into heat
};

// Finnie (1960) micro-cutting constants.
struct FinnieConstants {
  double flow_pressure_pa = 0;      // p: horizontal flow stress at the tip
  double force_ratio_K = 2.0;       // K: vertical / horizontal force
  double depth_ratio_psi = 2.0;     // psi: contact length / depth of cut
  double cutting_fraction = 1.0;    // c: fraction of particles cutting ideally
  std::string source;
};

// Bitter (1963) deformation + cutting wear constants.
struct BitterConstants {
  double elastic_load_limit_pa = 0;       // y: stress at which the target yields under the particle
  double deformation_wear_factor_j_m3 = 0;  // epsilon: energy to remove unit volume by deformation
  double cutting_wear_factor_j_m3 = 0;      // rho (Q): energy to remove unit volume by cutting
  std::string source;
};

// Fracture toughness, for the crack-band failure model: the energy per unit
// crack area is G_f = (1 - nu^2) K_IC^2 / E (plane strain; Irwin 1957).
struct FractureData {
  double K_IC_pa_sqrt_m = 0;  // plane-strain fracture toughness
  std::string source;
};

struct MaterialData {
  std::string name;
  std::string description;
  std::string source;  // citation of the parameter set
  double density_kg_m3 = 0;
  ElasticData elastic;
  JohnsonCookStrength strength;
  JohnsonCookDamage damage;
  GruneisenEos eos;
  ThermalData thermal;
  bool has_finnie = false;
  FinnieConstants finnie;
  bool has_bitter = false;
  BitterConstants bitter;
  bool has_fracture = false;
  FractureData fracture;
  // Vickers hardness, for the Oka et al. (2005) export form (no tier uses it).
  bool has_hardness = false;
  double vickers_hardness_pa = 0;
  std::string hardness_source;
  // G_f [J/m^2] from K_IC and the elastic constants (0 without fracture data).
  double fracture_energy_j_m2() const;
};

// Rejects physically impossible values; `pointer` is the JSON pointer of the
// material block, prefixed to every error.
void validate_material(const MaterialData& m, const std::string& pointer);

}  // namespace erosion
