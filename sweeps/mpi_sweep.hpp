#pragma once
// A sweep across the ranks of an MPI job (`mpirun -n K erosion run ...`).
// Rank 0 hands out cases one at a time, largest expected cost first; every
// rank, rank 0 included, runs the cases it is handed with its OpenMP threads
// and writes their case files into the shared DIR itself (the same atomic
// files as a one-process run), then asks for the next; rank 0 reduces once
// all are stored. Nothing but case indices and statuses crosses the network.
// A rank that dies loses the case it was running; rerunning the same command
// runs what is not stored. Without an MPI build (CMake found no MPI), a run
// under an MPI launcher is refused rather than run K times over.
#include <atomic>
#include <string>

#include "sweeps/run_sweep.hpp"

namespace erosion {

// True when this process was started by an MPI launcher with more than one
// rank (mpirun/mpiexec of Open MPI or MPICH, srun with PMI): the
// launchers' environment variables say so.
bool launched_by_mpi();

// True when the build has MPI.
bool mpi_available();

// The whole sweep on every rank (each rank calls it with the same spec and
// DIR). On rank 0 the outcome is that of run_sweep; the other ranks return
// shard_done once the sweep is reduced. Ranks that run different builds or
// different specs make every rank return ranks_disagree, naming them.
RunOutcome run_sweep_mpi(const SweepSpec& spec, const std::string& out_dir, const RunOptions& options,
                         const std::atomic<bool>& stop, bool& is_rank0);

}  // namespace erosion
