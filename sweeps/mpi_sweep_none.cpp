// The build without MPI: a run under an MPI launcher is refused (each rank
// would run the whole sweep into the same folder).
#include <stdexcept>

#include "sweeps/mpi_sweep.hpp"

namespace erosion {

bool mpi_available() { return false; }

RunOutcome run_sweep_mpi(const SweepSpec&, const std::string&, const RunOptions&, const std::atomic<bool>&,
                         bool& is_rank0) {
  is_rank0 = true;
  throw std::runtime_error("this build has no MPI (erosion run refuses a launch with several ranks before this)");
}

}  // namespace erosion
