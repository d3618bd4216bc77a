#pragma once
// splitmix64 (Steele, Lea & Flood 2014): a tiny, well-mixed generator that
// gives the same numbers on every compiler (unlike the distributions of
// <random>), for aim points and replicate seeds.
#include <cstdint>

namespace erosion {

inline std::uint64_t splitmix64(std::uint64_t& s) {
  std::uint64_t z = (s += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// Uniform in [0, 1) with 53 random bits.
inline double unit_uniform(std::uint64_t& s) { return static_cast<double>(splitmix64(s) >> 11) * 0x1.0p-53; }

}  // namespace erosion
