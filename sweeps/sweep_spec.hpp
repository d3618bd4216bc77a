#pragma once
// The sweep spec (results-schema/sweep-spec.schema.json): what varies (the
// angle x velocity grid), how each point is evaluated (material, erodent,
// impacts, model tier) and what is recorded (output options).
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "api/case_spec.hpp"
#include "sweeps/checks.hpp"

namespace erosion {

struct OutputOptions {
  std::vector<Tier> compare_tiers;  // closed forms drawn beside the chosen tier
  bool plots = true;
  double snapshot_interval_s = 0;  // ParaView snapshots of the discretised tiers; 0: none
};

// How a case's erosion rate is read from its impacts (the spec's "rate").
enum class RemovedMass { failed_and_detached, failed };
struct RateOptions {
  RemovedMass removed = RemovedMass::failed_and_detached;
  bool steady_state = false;  // also the steady-state rate (sweeps/steady_state.hpp)
};

// Multi-fidelity: the model's tier at a few grid points corrects a cheap
// tier run everywhere (sweeps/multi_fidelity.hpp).
struct MultiFidelity {
  bool on = false;
  Tier cheap = Tier::ode;
  std::vector<std::pair<long long, long long>> points;  // (angle, velocity) in milli-units, on the grid
};

struct SweepSpec {
  std::string name;
  std::string description;
  MaterialData material;
  ErodentSpec erodent;
  ImpactSpec impacts;
  int replicates = 1;  // cases per grid point, each with its own seed (impact_pattern.hpp)
  RateOptions rate;
  ModelSpec model;
  std::vector<long long> angles_milli_deg;     // grid, exact in milli-units
  std::vector<long long> velocities_milli_m_s;
  MultiFidelity multi_fidelity;
  OutputOptions output;
  std::vector<Check> checks;  // verification specs only
  nlohmann::json resolved;  // the spec with defaults filled and the material inlined
};

// Checks j against the schema, then maps it to the structs (defaults filled,
// the material found from spec_dir: sweeps/material_search.hpp), then checks
// the rules across fields (sweeps/spec_rules.hpp). Throws InputError naming
// the JSON pointer and the rule.
SweepSpec parse_sweep_spec(const nlohmann::json& j, const std::string& spec_dir);
SweepSpec load_sweep_spec(const std::string& path);

}  // namespace erosion
