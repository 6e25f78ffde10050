// The little MPI the campaign needs: who am I, how many are we, and one collective that is also
// the barrier before rank 0 merges. Compiled against OpenMPI when the build found it
// (ANOMDIFF_HAVE_MPI, CMake option ANOMDIFF_MPI); otherwise every function is the 1-rank
// identity. MPI is initialised only when the process was launched by mpirun, so a plain
// `anomdiff campaign` never touches it.
#pragma once

namespace anomdiff::validation {

// True when this binary was built with MPI.
[[nodiscard]] bool built_with_mpi();

// Number of processes mpirun started (its environment: OMPI_COMM_WORLD_SIZE, PMIX/PMI), or 0
// when not launched by mpirun.
[[nodiscard]] int mpirun_world_size();

struct MpiWorld {
  bool active = false;  // MPI initialised (built with MPI and launched by mpirun)
  int rank = 0;
  int size = 1;
};

// Initialises MPI on the first call when built with it and launched by mpirun (MPI_Finalize
// runs at exit); afterwards returns the same answer. Throws std::invalid_argument when launched
// by mpirun with more than one process but built without MPI: every process would then run
// the whole campaign into the same directories.
[[nodiscard]] MpiWorld mpi_world();

// Sum of `value` over all ranks, returned on every rank; all ranks must call it (it is the
// barrier). The identity when MPI is not active.
[[nodiscard]] long mpi_sum(long value);

}  // namespace anomdiff::validation
