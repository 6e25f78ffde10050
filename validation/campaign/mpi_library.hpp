// The MPI library, opened on first use (dlopen) instead of linked into every program.
//
// Why: linking Open MPI loads seven shared objects (libmpi, Open RTE, Open PAL, hwloc, two of
// libevent, udev) into every process, ~1.6 ms of every command's start-up on the machines this
// runs on (an empty program linked with libmpi: 1.8 -> 3.4 ms, perf stat -r 50), for a campaign
// under mpirun that only some runs are. As core/detail/hdf5_library.hpp does for HDF5, the
// campaign reaches MPI through this table, which costs nothing until mpirun launched us.
//
// mpi.h is included for the types only: Open MPI's handles (MPI_COMM_WORLD, MPI_LONG, MPI_SUM)
// are addresses of the library's globals, and must not be used: the members below stand for
// them. A program that used one would fail to link (nothing links MPI).
#pragma once

#ifdef ANOMDIFF_HAVE_MPI
// The C API only: OpenMPI's deprecated C++ bindings do not compile cleanly with -Wextra.
#define OMPI_SKIP_MPICXX 1
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>

namespace anomdiff::validation::detail {

struct MpiLibrary {
  decltype(&::MPI_Init) init = nullptr;
  decltype(&::MPI_Initialized) initialized = nullptr;
  decltype(&::MPI_Finalize) finalize = nullptr;
  decltype(&::MPI_Finalized) finalized = nullptr;
  decltype(&::MPI_Comm_rank) comm_rank = nullptr;
  decltype(&::MPI_Comm_size) comm_size = nullptr;
  decltype(&::MPI_Allreduce) allreduce = nullptr;
  MPI_Comm comm_world{};
  MPI_Datatype long_type{};
  MPI_Op sum{};
};

// Opened on the first call (thread-safe); throws std::runtime_error naming the library and
// dlerror's reason when it cannot be opened or lacks a symbol.
[[nodiscard]] const MpiLibrary& mpi_library();

}  // namespace anomdiff::validation::detail
#endif
