// The build without MPI: a run under an MPI launcher is refused (each rank
// would run the whole sweep into the same folder).
#include <stdexcept>

#include "sweeps/mpi_sweep.hpp"

namespace erosion {

bool mpi_available() { return false; }

RunOutcome run_sweep_mpi(const SweepSpec&, const std::string&, const RunOptions&, const std::atomic<bool>&,
                         bool& is_rank0) {
  is_rank0 = true;
  throw std::runtime_error(
      "this erosion was built without MPI, but it runs under an MPI launcher with several ranks: each would run "
      "the whole sweep. Install libopenmpi-dev and rebuild (CMake finds it), or run one process with -j");
}

}  // namespace erosion
