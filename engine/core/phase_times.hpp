#pragma once
// Wall time spent in each phase of the explicit loop's step
// (integrate/explicit_loop.hpp), summed over the steps since the start or
// since a resume from a checkpoint (not archived).
// Where the time of a case goes, and how each part scales with threads.
#include <array>
#include <chrono>
#include <cstddef>

namespace erosion {

enum class LoopPhase : std::size_t {
  kick_particles,   // particles and spheres
  kick_nodes,       // mesh nodes, tied particles
  settle,
  drift,
  neighbours,       // particles' neighbour list, ghosts
  particle_forces,  // velocity gradient, material, forces
  contact,
  element_forces,   // mesh elements and the tie
  ledger,           // contact record and energy books
  stable_dt,
  count
};

constexpr std::array<const char*, static_cast<std::size_t>(LoopPhase::count)> kLoopPhaseNames = {
    "kick_particles", "kick_nodes", "settle", "drift", "neighbours", "particle_forces", "contact",
    "element_forces", "ledger", "stable_dt"};

struct PhaseTimes {
  std::array<double, static_cast<std::size_t>(LoopPhase::count)> seconds{};  // in LoopPhase order
};

// Marks the end of each phase: the time since the last mark goes to it.
class PhaseClock {
 public:
  explicit PhaseClock(PhaseTimes& t) : t_(t), last_(std::chrono::steady_clock::now()) {}
  void mark(LoopPhase p) {
    const auto now = std::chrono::steady_clock::now();
    t_.seconds[static_cast<std::size_t>(p)] += std::chrono::duration<double>(now - last_).count();
    last_ = now;
  }

 private:
  PhaseTimes& t_;
  std::chrono::steady_clock::time_point last_;
};

}  // namespace erosion
