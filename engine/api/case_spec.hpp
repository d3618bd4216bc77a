#pragma once
// What the engine is asked to compute for one point of a sweep. Built and
// validated by sweeps/ (or a test); the engine trusts it.
#include <cstdint>
#include <string>

#include "api/material_data.hpp"

namespace erosion {

enum class Tier { finnie, bitter, ode, sph, fe, sph_fe };
inline bool is_discrete(Tier t) { return t == Tier::sph || t == Tier::fe || t == Tier::sph_fe; }
const char* tier_name(Tier t);
bool tier_from_name(const std::string& name, Tier& out);

struct ErodentSpec {
  double diameter_m = 0;
  double density_kg_m3 = 0;
  bool rigid = true;
  double radius_m() const { return 0.5 * diameter_m; }
  double mass_kg() const;
};

// same_point: every sphere at the origin; footprint: uniform in a disc;
// patch: uniform over a square patch (the steady-state measure).
enum class ImpactPattern { same_point, footprint, patch };

// How a material point fails once damage is on (materials/crack_band.hpp):
//   jc          the reference study's: Johnson-Cook damage, removal at D = 1;
//   crack_band  Johnson-Cook initiation, then softening over the plastic
//               displacement so that a crack dissipates G_f per unit area.
enum class FailureModel { jc, crack_band };
enum class Softening { linear, exponential };

// A patch left at side 0 spans this many crater diameters of the ODE tier's
// contact footprint (2 x its contact radius) on each side.
constexpr double kPatchCraterDiameters = 3.0;

struct ImpactSpec {
  int count = 5;
  ImpactPattern pattern = ImpactPattern::same_point;
  double footprint_radius_m = 0;  // footprint: offsets uniform in a disc of this radius
  double patch_side_m = 0;        // patch: side of the square; 0: planned (kPatchCraterDiameters crater diameters)
  std::uint64_t seed = 1;         // of this case (a replicate's own, derived by sweeps/)
  bool random() const { return pattern != ImpactPattern::same_point; }
};

// The seed of replicate r (1-based) of a case whose spec gives `seed`:
// replicate 1 keeps the seed, the others get well-separated streams.
std::uint64_t replicate_seed(std::uint64_t seed, int replicate);

// Single-particle ODE tier (rigid sphere ploughing a rigid-plastic half-space).
struct OdeParams {
  double constraint_factor = 3.0;      // flow pressure / flow stress (Tabor 1951)
  double tabor_strain_coeff = 0.2;     // representative strain = k a/R (Tabor 1951)
  double lip_fraction_alpha = 1.0;     // Hutchings (1981) alpha
  double failure_triaxiality = -1.0 / 3.0;  // s* of the stretched lip for eps_c
  double relative_tolerance = 1e-8;
};

// SPH tier: a target block made wholly of SPH particles (sph/ and scene/).
struct SphParams {
  double spacing_m = 0;             // particle spacing in the block
  double block_half_width_m = 0;    // block spans [-w, w] in x (and y for a full model); fe, sph-fe: 0 = planned
  double block_depth_m = 0;         // block spans [-depth, 0] in z; sph: its bottom two layers are held
  bool half_model = true;           // symmetry plane y = 0 (needs every aim point on it)
  double cfl = 0.3;
  double smoothing_ratio = 1.2;
  double artificial_stress = 0.3;
  double av_alpha = 1.0, av_beta = 2.0;
  double end_time_factor = 1.5;     // run ends at this x the time of the last impact
  double launch_gap_m = 0;          // each sphere starts this high above its first contact (free flight); 0: 0.1 spacing
  // Settling: after each impact (and before the end state is measured) the
  // target is damped to rest before the next sphere starts, in place of a
  // long free flight; it ends when the target's kinetic energy is below
  // settle_tolerance x one sphere's.
  bool settle = true;
  double settle_tolerance = 1e-3;
  double settle_rate_per_s = 0;     // damping rate; 0: c_s / erodent radius
  // "rest": the kinetic energy alone is below the tolerance; "equilibrium":
  // the kinetic energy plus what the out-of-balance forces would give in one
  // damping time (so an overdamped target still creeping is not at rest).
  bool settle_to_equilibrium = false;
  bool heating = true, failure = true;  // adiabatic heating; damage and failure
  FailureModel failure_model = FailureModel::jc;
  Softening softening = Softening::linear;  // crack_band only
  double fracture_energy_scale = 1.0;        // crack_band: G_f x this (a sensitivity study)
  double friction_coefficient = 0;  // Coulomb, sphere-target (the sphere spins); 0: frictionless
  // kappa of the spheres' penalty contact with the particles, k = kappa m / dt^2
  // (contact/penalty_contact.hpp): with k tied to the step, the answer moves
  // with the step (docs/speed-accuracy/contact-stiffness.md).
  double contact_stiffness = 0.2;
  double damage_radius_m = 0;       // SPH particles: non-local damage averaging radius; 0: local damage
  // Random aim points: each impact integrates only a box around its crater
  // grown by this many ODE contact radii (scene/active_region.hpp); < 0: the whole target.
  double active_region_margin_radii = -1;
};

// fe and sph-fe tiers: a graded hex8 block [-W, W] x [0, W] x [-D, 0] (the
// SphParams block) with a fine zone under the impacts: uniform elements of
// the spacing (fe), or an SPH zone tied to the mesh (sph-fe).
// Sizes left at 0 are planned by the scene builder (scene/scene_plan.hpp).
enum class WaveClearance { run, contact };
struct FeParams {
  double zone_half_width_m = 0;     // fine / SPH zone [-w, w] x [0, w] x [-d, 0]; 0: planned
  double zone_depth_m = 0;          // 0: planned
  WaveClearance clearance = WaveClearance::run;  // planned block: no reflection back before the run / a contact ends
  double growth_ratio = 1.3;        // element size ratio outside the zone (tensor grading)
  bool nested = false;              // nested cubes coarsening 2:1 (fe/nested_mesh.hpp) instead of the tensor grading
  int nested_layers = 3;            // elements across each shell of the nested mesh
  bool absorbing = true;            // dampers on the bottom and outer faces (else they are held)
  bool hourglass_stiffness = false; // Flanagan-Belytschko stiffness form (else viscous)
  double hourglass = 0.1;           // hourglass coefficient: Q_hg (viscous, 0.1) or epsilon (stiffness, 0.05)
  double mesh_cfl = 0.6;            // time-step safety factor on the element step (cfl acts on the particles)
  int subcycle_levels = 0;          // multi-time-step mesh: elements stepped at up to 2^this x the loop's step (0: off)
  double bulk_q1 = 1.5, bulk_q2 = 0.06;
};

struct ModelSpec {
  Tier tier = Tier::ode;
  OdeParams ode;
  SphParams sph;  // sph, fe and sph-fe: spacing, block, time step, SPH options, end rule
  FeParams fe;    // fe and sph-fe
};

struct CaseSpec {
  std::string id;
  std::string history_key;  // names the case's impact history: its id without the impact count (checkpoints)
  double angle_deg = 90;     // from the surface: 90 = normal impact
  double velocity_m_s = 0;   // impact speed
  MaterialData material;
  ErodentSpec erodent;
  ImpactSpec impacts;
  ModelSpec model;
};

}  // namespace erosion
