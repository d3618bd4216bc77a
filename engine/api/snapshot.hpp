#pragma once
// The state of a discretised case at one time, for visualisation (ParaView).
// Filled by the engine only when an observer asks for snapshots; copies, so
// that the writer may take its time.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace erosion {

// Fields per point / element, all the same length as the owner's count.
struct SnapshotFields {
  std::vector<std::pair<std::string, std::vector<double>>> scalars;  // name -> value per point
  std::vector<double> velocity;                                      // 3 per point [m/s]
};

struct Snapshot {
  int index = 0;
  double time_s = 0;
  std::vector<double> particle_xyz;   // 3 per real particle [m]
  SnapshotFields particles;           // plastic_strain, damage, temperature_k, von_mises_pa, failed
  std::vector<double> node_xyz;       // 3 per node [m]
  std::vector<double> node_velocity;  // 3 per node [m/s]
  std::vector<std::int32_t> hexes;    // 8 node indices per element not eroded
  std::vector<std::pair<std::string, std::vector<double>>> element_scalars;  // per element listed in hexes
  std::vector<double> sphere_xyz, sphere_radius;  // spheres launched so far
};

}  // namespace erosion
