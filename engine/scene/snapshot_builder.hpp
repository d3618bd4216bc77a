#pragma once
// Copies the state of a discretised case into a Snapshot.
#include <vector>

#include "api/snapshot.hpp"
#include "fe/fe_body.hpp"
#include "sph/particles.hpp"
#include "sph/rigid_sphere.hpp"

namespace erosion {

Snapshot build_snapshot(int index, double time_s, const sph::Particles& p, const fe::FeBody* body,
                        const std::vector<sph::RigidSphere>& spheres);

}  // namespace erosion
