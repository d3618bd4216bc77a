#pragma once
// The discretised tiers: N rigid spheres hit a target one after another.
//   sph     a block made wholly of SPH particles, its bottom two layers held;
//   fe      a graded hex8 block with a fine zone under the impacts;
//   sph-fe  the same block with the fine zone made of SPH particles tied to the mesh.
// Each sphere starts just clear of the surface aimed at its aim point, and
// the next starts when the one before has left contact (no free flight).
// The run ends at end_time_factor x the time of the last impact and once the
// last sphere has left.
#include "api/case_result.hpp"
#include "api/case_spec.hpp"
#include "api/run_case.hpp"

namespace erosion {

CaseResult run_discrete_impacts(const CaseSpec& spec, Observer& observer);

}  // namespace erosion
