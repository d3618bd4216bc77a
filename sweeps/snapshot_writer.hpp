#pragma once
// ParaView output of one case: DIR/snapshots/<id>.h5 holds the heavy data,
// one group per snapshot; DIR/snapshots/<id>.xmf (XDMF 3) describes it as a
// temporal collection of three grids: particles (poly-vertices), mesh
// (hexahedra, eroded elements left out) and spheres. The .xmf is rewritten
// after every snapshot (through a rename), so it is valid at any moment of
// a run.
#include <cstddef>
#include <string>
#include <vector>

#include "api/snapshot.hpp"

namespace erosion {

class SnapshotWriter {
 public:
  SnapshotWriter(const std::string& dir, const std::string& id);
  void write(const Snapshot& s);
  const std::string& xmf_path() const { return xmf_path_; }

 private:
  struct Written {
    int index;
    double time_s;
    std::size_t particles, nodes, hexes, spheres;
    std::vector<std::string> particle_scalars, element_scalars;
  };
  void write_xmf() const;
  std::string h5_path_, h5_name_, xmf_path_;
  std::vector<Written> written_;
};

}  // namespace erosion
