#pragma once
// Expands a sweep into its cases. A case id names its grid point and carries
// a hash of every parameter that changes its result, e.g. a30_v075-1f3a9c0e;
// with replicates, a30_v075_r2-... (each replicate its own seed).
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "api/case_spec.hpp"
#include "sweeps/sweep_spec.hpp"

namespace erosion {

struct SweepCase {
  CaseSpec spec;
  long long angle_milli_deg = 0;
  long long velocity_milli_m_s = 0;
  int replicate = 1;          // 1..replicates of its grid point
  std::string param_hash;     // 16 hex digits
  nlohmann::json canonical;   // what was hashed
};

std::vector<SweepCase> expand_sweep(const SweepSpec& sweep);

// Canonical, float-safe form of one case (grid values in integer milli-units)
// and its FNV-1a 64-bit hash.
nlohmann::json canonical_case(const SweepSpec& sweep, long long angle_milli, long long velocity_milli,
                              int replicate = 1);
std::string hash_hex(const std::string& text);
std::string milli_label(long long milli, int int_digits);  // 75000 -> "075", 22500 -> "22p5"

}  // namespace erosion
