#pragma once
// Verlet neighbour list from a uniform cell grid: particles are binned by a
// counting sort on their cell keys (O(N)), then each particle gathers the
// candidates of the 27 cells around it within support + skin. The list is
// CSR (start, index) and is rebuilt only when some particle has moved more
// than skin/2 since the last build. The scan runs on all threads, each over a
// contiguous range of points: the list is the same at any thread count.
// Buffers keep their capacity between builds, so a rebuild allocates nothing
// once the list has reached its size.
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
  // The grid spans at most this box; points outside it (debris flying off)
  // fall into its boundary cells. Without it, a few particles millimetres
  // away stretched the grid until its cells held hundreds of particles each
  // (the build then took 58 % of a 20-impact patch case). The pairs found do
  // not depend on it: clamping to the grid never separates points within a
  // cell of each other, and every candidate is checked by its distance.
  void limit_grid(const double lo[3], const double hi[3]) {
    for (int d = 0; d < 3; ++d) {
      limit_lo_[d] = lo[d];
      limit_hi_[d] = hi[d];
    }
    limited_ = true;
  }

 private:
  // Bins points [0, n) into cells: lo_, dim_, inv_, key_, cell_start_, sorted_.
  void bin(const double* x, const double* y, const double* z, std::size_t n, double radius);
  void cell_of(double x, double y, double z, std::int64_t c[3]) const {
    const double p[3] = {x, y, z};
    for (int d = 0; d < 3; ++d) {  // clamped into the grid (limit_grid)
      const double f = (p[d] - lo_[d]) * inv_;
      c[d] = f <= 0.0 ? 0 : std::min<std::int64_t>(static_cast<std::int64_t>(std::min(f, 1e15)), dim_[d] - 1);
    }
  }

  double radius_ = 0;
  double lo_[3] = {0, 0, 0}, hi_[3] = {0, 0, 0}, inv_ = 1;
  bool limited_ = false;
  double limit_lo_[3] = {0, 0, 0}, limit_hi_[3] = {0, 0, 0};
  std::int64_t dim_[3] = {1, 1, 1};
  std::vector<std::pair<std::uint64_t, std::int32_t>> morton_;
  std::vector<std::int64_t> key_;
  std::vector<std::int32_t> cell_start_, cursor_, sorted_;
  std::vector<std::size_t> start_;
  std::vector<std::int32_t> index_;
  std::vector<std::vector<std::int32_t>> thread_index_;  // per thread's range of query points, during a build
};

}  // namespace erosion::sph
