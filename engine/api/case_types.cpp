// Names and derived values of the api's case types.
#include <cmath>

#include "api/case_result.hpp"
#include "api/case_spec.hpp"
#include "core/splitmix.hpp"

namespace erosion {

const char* tier_name(Tier t) {
  switch (t) {
    case Tier::finnie: return "finnie";
    case Tier::bitter: return "bitter";
    case Tier::ode: return "ode";
    case Tier::sph: return "sph";
    case Tier::fe: return "fe";
    case Tier::sph_fe: return "sph-fe";
  }
  return "?";
}

bool tier_from_name(const std::string& name, Tier& out) {
  for (Tier t : {Tier::finnie, Tier::bitter, Tier::ode, Tier::sph, Tier::fe, Tier::sph_fe})
    if (name == tier_name(t)) { out = t; return true; }
  return false;
}

const char* status_name(CaseStatus s) {
  switch (s) {
    case CaseStatus::ok: return "ok";
    case CaseStatus::failed: return "failed";
    case CaseStatus::unstable: return "unstable";
  }
  return "?";
}

bool status_from_name(const std::string& name, CaseStatus& out) {
  for (CaseStatus s : {CaseStatus::ok, CaseStatus::failed, CaseStatus::unstable})
    if (name == status_name(s)) { out = s; return true; }
  return false;
}

double ErodentSpec::mass_kg() const {
  const double r = radius_m();
  return density_kg_m3 * 4.0 / 3.0 * M_PI * r * r * r;
}

std::uint64_t replicate_seed(std::uint64_t seed, int replicate) {
  if (replicate <= 1) return seed;
  // (seed, r) hashed through splitmix: seeds 1, 2, ... of a spec and
  // replicates 2, 3, ... of each give unrelated streams.
  std::uint64_t s = seed ^ (0xd1b54a32d192ed03ULL * static_cast<std::uint64_t>(replicate));
  return splitmix64(s);
}

}  // namespace erosion
