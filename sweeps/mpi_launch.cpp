#include <cstdlib>

#include "sweeps/mpi_sweep.hpp"

namespace erosion {

bool launched_by_mpi() {
  // Open MPI's mpirun; MPICH's hydra and Slurm's srun --mpi=pmi2 (PMI);
  // srun with PMIx names the rank and Slurm the task count.
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"})
    if (const char* v = std::getenv(name)) return std::atoi(v) > 1;
  if (std::getenv("PMIX_RANK"))
    if (const char* v = std::getenv("SLURM_NTASKS")) return std::atoi(v) > 1;
  return false;
}

}  // namespace erosion
