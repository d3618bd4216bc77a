#include "sph/neighbour_list.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include <omp.h>

namespace erosion::sph {

void NeighbourList::bin(const double* x, const double* y, const double* z, std::size_t n, double radius) {
  double lx = x[0], ly = y[0], lz = z[0], hx = x[0], hy = y[0], hz = z[0];  // (min and max are exact on any thread count)
#pragma omp parallel for schedule(static) reduction(min : lx, ly, lz) reduction(max : hx, hy, hz)
  for (std::size_t i = 1; i < n; ++i) {
    lx = std::min(lx, x[i]); hx = std::max(hx, x[i]);
    ly = std::min(ly, y[i]); hy = std::max(hy, y[i]);
    lz = std::min(lz, z[i]); hz = std::max(hz, z[i]);
  }
  lo_[0] = lx; lo_[1] = ly; lo_[2] = lz;
  hi_[0] = hx; hi_[1] = hy; hi_[2] = hz;
  if (limited_)
    for (int d = 0; d < 3; ++d) {
      lo_[d] = std::max(lo_[d], limit_lo_[d]);
      hi_[d] = std::max(lo_[d], std::min(hi_[d], limit_hi_[d]));
    }
  // Cells at least `radius` wide (so 27 cells cover the search sphere), and
  // wider when stray particles would make the grid much larger than N.
  double cell = radius;
  const double volume = (hi_[0] - lo_[0] + radius) * (hi_[1] - lo_[1] + radius) * (hi_[2] - lo_[2] + radius);
  const double max_cells = 4.0 * static_cast<double>(n) + 1000.0;
  if (volume / (cell * cell * cell) > max_cells) cell = std::cbrt(volume / max_cells);
  inv_ = 1.0 / cell;
  for (int d = 0; d < 3; ++d) dim_[d] = static_cast<std::int64_t>((hi_[d] - lo_[d]) * inv_) + 1;
  const std::int64_t cells = dim_[0] * dim_[1] * dim_[2];

  key_.resize(n);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    std::int64_t c[3];
    cell_of(x[i], y[i], z[i], c);
    key_[i] = (c[2] * dim_[1] + c[1]) * dim_[0] + c[0];
  }
  // Counting sort by cell key (stable: within a cell the input order).
  cell_start_.assign(static_cast<std::size_t>(cells) + 1, 0);
  for (std::size_t i = 0; i < n; ++i) ++cell_start_[key_[i] + 1];
  for (std::int64_t c = 0; c < cells; ++c) cell_start_[c + 1] += cell_start_[c];
  sorted_.resize(n);
  cursor_.assign(cell_start_.begin(), cell_start_.end() - 1);
  for (std::size_t i = 0; i < n; ++i) sorted_[cursor_[key_[i]]++] = static_cast<std::int32_t>(i);
}

namespace {

// The bits of a 21-bit coordinate spread to every third bit (Morton order).
std::uint64_t spread3(std::uint64_t v) {
  v &= 0x1fffff;
  v = (v | v << 32) & 0x1f00000000ffffULL;
  v = (v | v << 16) & 0x1f0000ff0000ffULL;
  v = (v | v << 8) & 0x100f00f00f00f00fULL;
  v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
  v = (v | v << 2) & 0x1249249249249249ULL;
  return v;
}

}  // namespace

bool NeighbourList::cell_order(const double* x, const double* y, const double* z, std::size_t n, double radius,
                               std::vector<std::int32_t>& order) {
  order.resize(n);
  if (n == 0) return false;
  bin(x, y, z, n, radius);
  // Cells in Morton (Z) order: nearby cells are near in memory along all three axes,
  // not only along x as with a row-major key.
  morton_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    std::int64_t c[3];
    cell_of(x[i], y[i], z[i], c);
    const std::uint64_t code = spread3(c[0]) | spread3(c[1]) << 1 | spread3(c[2]) << 2;
    morton_[i] = {code, static_cast<std::int32_t>(i)};
  }
  std::sort(morton_.begin(), morton_.end());  // ties by index: stable within a cell
  bool moved = false;
  for (std::size_t k = 0; k < n; ++k) {
    order[k] = morton_[k].second;
    moved = moved || order[k] != static_cast<std::int32_t>(k);
  }
  return moved;
}

void NeighbourList::build(const double* x, const double* y, const double* z, std::size_t n, std::size_t n_query,
                          double radius) {
  radius_ = radius;
  if (n == 0) {
    start_.assign(n_query + 1, 0);
    index_.clear();
    return;
  }
  bin(x, y, z, n, radius);
  const std::int64_t* dim = dim_;
  auto cell_of = [&](std::size_t i, std::int64_t c[3]) { this->cell_of(x[i], y[i], z[i], c); };
  start_.assign(n_query + 1, 0);
  const double r2 = radius * radius;
  // Each thread scans a contiguous range of query points into its own
  // buffer (reused), counting per point; the ranges are then copied in
  // order, so the list is the serial scan's, whatever the thread count.
  if (thread_index_.size() < static_cast<std::size_t>(omp_get_max_threads()))
    thread_index_.resize(static_cast<std::size_t>(omp_get_max_threads()));
#pragma omp parallel
  {
    const std::size_t t = static_cast<std::size_t>(omp_get_thread_num()), nt = static_cast<std::size_t>(omp_get_num_threads());
    const std::size_t first = n_query * t / nt, last = n_query * (t + 1) / nt;
    // The thread's buffer is moved to its own stack for the scan: the
    // vectors' pointers sit side by side in thread_index_, and pushing to
    // them there made the threads fight over one cache line.
    std::vector<std::int32_t> out;
    out.swap(thread_index_[t]);
    out.clear();
    for (std::size_t i = first; i < last; ++i) {
      const std::size_t before = out.size();
      std::int64_t c[3];
      cell_of(i, c);
      for (std::int64_t dz = -1; dz <= 1; ++dz) {
        const std::int64_t cz = c[2] + dz;
        if (cz < 0 || cz >= dim[2]) continue;
        for (std::int64_t dy = -1; dy <= 1; ++dy) {
          const std::int64_t cy = c[1] + dy;
          if (cy < 0 || cy >= dim[1]) continue;
          for (std::int64_t dx = -1; dx <= 1; ++dx) {
            const std::int64_t cx = c[0] + dx;
            if (cx < 0 || cx >= dim[0]) continue;
            const std::int64_t cell = (cz * dim[1] + cy) * dim[0] + cx;
            for (std::int32_t k = cell_start_[cell]; k < cell_start_[cell + 1]; ++k) {
              const std::int32_t j = sorted_[k];
              if (static_cast<std::size_t>(j) == i) continue;
              const double ddx = x[j] - x[i], ddy = y[j] - y[i], ddz = z[j] - z[i];
              if (ddx * ddx + ddy * ddy + ddz * ddz < r2) out.push_back(j);
            }
          }
        }
      }
      start_[i + 1] = out.size() - before;  // the count, summed below
    }
#pragma omp barrier
#pragma omp single
    {
      for (std::size_t i = 0; i < n_query; ++i) start_[i + 1] += start_[i];
      index_.resize(start_[n_query]);
    }
    std::copy(out.begin(), out.end(), index_.begin() + static_cast<std::ptrdiff_t>(start_[first]));
    out.swap(thread_index_[t]);  // (its capacity kept for the next build)
  }
}

}  // namespace erosion::sph
