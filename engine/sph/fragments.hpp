#pragma once
// Fragments: intact material cut off from the target. Intact particles are
// bonded when closer than `bond` (1.5 spacings: the lattice's face, edge and
// corner neighbours, not a particle two spacings away); the heaviest
// connected cluster is the target, every other cluster a fragment. A failed
// particle bonds to nothing (it is debris on its own and counts as failed
// mass). Union-find with path halving over the candidate pairs of the
// neighbour list.
#include <cstdint>
#include <vector>

#include "sph/neighbour_list.hpp"

namespace erosion::sph {

struct Clusters {
  std::vector<std::uint8_t> on_target;  // per particle: intact and in the target cluster
  double target_mass = 0;
  double fragment_mass = 0;             // intact mass off the target
  int fragments = 0;                    // clusters off the target
  double largest_fragment_mass = 0;
};

// Points [0, n) of the list are the particles; list entries >= n (ghosts) are ignored.
Clusters find_clusters(const double* x, const double* y, const double* z, const double* mass,
                       const std::uint8_t* failed, std::size_t n, const NeighbourList& list, double bond);

}  // namespace erosion::sph
