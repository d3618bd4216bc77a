#pragma once
// Non-local Johnson-Cook damage. Each step's local increments dD = d_eps/eps_f
// are averaged over a sphere of fixed radius R before they are added:
//   dD_i = sum_j w_ij V_j dD_j / sum_j w_ij V_j,   w = (1 - r_ij^2 / R^2)^2,
// over the intact particles j within R of i, i itself included (a
// normalised bell-shaped weight: Pijaudier-Cabot & Bazant, J. Eng. Mech. 113
// (1987) 1512; Bazant & Jirasek, J. Eng. Mech. 128 (2002) 1119). A particle
// then fails only when the strain is spread over a length of order R, not
// over one spacing, so the failed mass stops following the spacing once the
// spacing is well below R. Only particles near a damaging one are visited, in
// a fixed order: the result does not depend on the number of threads.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "sph/neighbour_list.hpp"
#include "sph/particles.hpp"

namespace erosion::sph {

class NonlocalDamage {
 public:
  explicit NonlocalDamage(double radius = 0) : radius_(radius) {}
  bool on() const { return radius_ > 0; }
  double radius() const { return radius_; }
  // After the particles' list is rebuilt: candidates within R + skin of each
  // real particle (the particles' own list is used when it reaches that far).
  void rebuild(const Particles& p, const NeighbourList& particle_list, double skin);
  // Where the material update writes each real particle's local increment.
  double* local_increments(std::size_t n_real);
  // Adds the averaged increments to the damage; points reaching D = 1 fail
  // (deviator zeroed; this step's forces already hold their stress).
  // Returns the number of new failures.
  std::size_t apply(Particles& p);

 private:
  double radius_ = 0;
  const NeighbourList* list_ = nullptr;
  NeighbourList own_;
  std::vector<double> local_, averaged_;
  std::vector<std::uint8_t> receives_;
  std::vector<std::int32_t> active_, receivers_;
};

}  // namespace erosion::sph
