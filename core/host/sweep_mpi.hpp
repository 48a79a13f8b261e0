#pragma once
// The Open MPI backend of `mthrl sweep` (compiled only when CMake finds MPI): under
// `mpirun -n K mthrl sweep FILE`, every rank is one worker. Rank 0 holds the queue and hands out
// the next run to whichever rank reports back first (a dynamic master-worker scheme, so runs of
// uneven length balance), works on runs itself on a second thread, and aggregates. A rank's
// runs are child processes like the local backend's, so a run that crashes fails alone.

#include <cstddef>
#include <string>
#include <vector>

#include "sweep_plan.hpp"

namespace mthrl::host {

// Runs the plan over the MPI ranks. On rank 0 returns the number of failed runs and sets
// `aggregates`; on the other ranks returns 0 and clears it.
std::size_t run_mpi(const SweepPlan& plan, const std::vector<std::string>& global_args,
                    bool& aggregates);

}  // namespace mthrl::host
