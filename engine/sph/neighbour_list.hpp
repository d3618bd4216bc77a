#pragma once
// Verlet neighbour list from a uniform cell grid: particles are binned by a
// counting sort on their cell keys (O(N)), then each particle gathers the
// candidates of the 27 cells around it within support + skin. The list is
// CSR (start, index) and is rebuilt only when some particle has moved more
// than skin/2 since the last build. Buffers keep their capacity between
// builds, so a rebuild allocates nothing once the list has reached its size.
#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

namespace erosion::sph {

class NeighbourList {
 public:
  // Builds the list over points [0, n) (real + ghosts) for the first n_query.
  void build(const double* x, const double* y, const double* z, std::size_t n, std::size_t n_query, double radius);
  std::size_t begin(std::size_t i) const { return start_[i]; }
  std::size_t end(std::size_t i) const { return start_[i + 1]; }
  const std::int32_t* index() const { return index_.data(); }
  std::size_t pairs() const { return index_.size(); }
  double radius() const { return radius_; }
  // The order of points [0, n) by cell of a grid `radius` wide, cells in
  // Morton order (stable within a cell): neighbours in space become
  // neighbours in memory. Returns false if that order is the present one.
  bool cell_order(const double* x, const double* y, const double* z, std::size_t n, double radius,
                  std::vector<std::int32_t>& order);

 private:
  // Bins points [0, n) into cells: lo_, dim_, inv_, key_, cell_start_, sorted_.
  void bin(const double* x, const double* y, const double* z, std::size_t n, double radius);
  void cell_of(double x, double y, double z, std::int64_t c[3]) const {
    c[0] = std::min<std::int64_t>(static_cast<std::int64_t>((x - lo_[0]) * inv_), dim_[0] - 1);
    c[1] = std::min<std::int64_t>(static_cast<std::int64_t>((y - lo_[1]) * inv_), dim_[1] - 1);
    c[2] = std::min<std::int64_t>(static_cast<std::int64_t>((z - lo_[2]) * inv_), dim_[2] - 1);
  }

  double radius_ = 0;
  double lo_[3] = {0, 0, 0}, hi_[3] = {0, 0, 0}, inv_ = 1;
  std::int64_t dim_[3] = {1, 1, 1};
  std::vector<std::pair<std::uint64_t, std::int32_t>> morton_;
  std::vector<std::int64_t> key_;
  std::vector<std::int32_t> cell_start_, cursor_, sorted_;
  std::vector<std::size_t> start_;
  std::vector<std::int32_t> index_;
};

}  // namespace erosion::sph
