#pragma once
// Reorders the first n records (of `width` values each) of an array:
// record k takes the old record order[k]. Entries past n (ghosts) are kept.
// `scratch` keeps its capacity, so a repeated reorder allocates nothing.
#include <cstddef>
#include <algorithm>
#include <cstdint>
#include <vector>

namespace erosion {

template <class T>
void permute_records(std::vector<T>& v, const std::int32_t* order, std::size_t n, std::size_t width,
                     std::vector<T>& scratch) {
  if (v.size() < n * width) return;  // not sized for these points (unused array)
  scratch.resize(n * width);
  for (std::size_t k = 0; k < n; ++k)
    for (std::size_t c = 0; c < width; ++c) scratch[k * width + c] = v[static_cast<std::size_t>(order[k]) * width + c];
  std::copy(scratch.begin(), scratch.end(), v.begin());
}

}  // namespace erosion
