#include "validation/campaign/mpi_library.hpp"

#ifdef ANOMDIFF_HAVE_MPI
#include <dlfcn.h>

#include <string>

#include "core/detail/shared_library.hpp"

// Set by validation/CMakeLists.txt from the library CMake's FindMPI found.
#ifndef ANOMDIFF_MPI_SONAME
#error "ANOMDIFF_MPI_SONAME (the MPI library's soname) is not defined"
#endif
#ifndef ANOMDIFF_MPI_PATH
#error "ANOMDIFF_MPI_PATH (the MPI library's file) is not defined"
#endif
#ifndef OPEN_MPI
#error "the MPI loader knows Open MPI's predefined handles only (globals named ompi_mpi_*)"
#endif

namespace anomdiff::validation::detail {

namespace {

// RTLD_GLOBAL: Open MPI's components, which it opens itself, resolve symbols of libmpi and
// Open PAL from the global scope.
void* open_library() {
  return core::detail::open_shared_library(ANOMDIFF_MPI_SONAME, ANOMDIFF_MPI_PATH,
                                           RTLD_NOW | RTLD_GLOBAL,
                                           "the MPI library (needed under mpirun)");
}

void* symbol(void* handle, const char* name) {
  return core::detail::shared_library_symbol(handle, name,
                                             std::string("the MPI library ") + ANOMDIFF_MPI_SONAME);
}

template <class Pointer>
void function(void* handle, Pointer& slot, const char* name) {
  slot = reinterpret_cast<Pointer>(symbol(handle, name));
}

MpiLibrary load() {
  // Never closed: MPI keeps its state until MPI_Finalize at exit.
  void* h = open_library();
  MpiLibrary m;
  function(h, m.init, "MPI_Init");
  function(h, m.initialized, "MPI_Initialized");
  function(h, m.finalize, "MPI_Finalize");
  function(h, m.finalized, "MPI_Finalized");
  function(h, m.comm_rank, "MPI_Comm_rank");
  function(h, m.comm_size, "MPI_Comm_size");
  function(h, m.allreduce, "MPI_Allreduce");
  // What Open MPI's MPI_COMM_WORLD, MPI_LONG and MPI_SUM expand to: the globals' addresses.
  m.comm_world = static_cast<MPI_Comm>(symbol(h, "ompi_mpi_comm_world"));
  m.long_type = static_cast<MPI_Datatype>(symbol(h, "ompi_mpi_long"));
  m.sum = static_cast<MPI_Op>(symbol(h, "ompi_mpi_op_sum"));
  return m;
}

}  // namespace

const MpiLibrary& mpi_library() {
  static const MpiLibrary library = load();
  return library;
}

}  // namespace anomdiff::validation::detail
#endif
