#include "validation/campaign/campaign_mpi.hpp"

#include <cstdlib>
#include <stdexcept>
#include <string>

#include "validation/campaign/mpi_library.hpp"

namespace anomdiff::validation {

namespace {

#ifdef ANOMDIFF_HAVE_MPI
extern "C" void finalize_mpi() {
  const detail::MpiLibrary& mpi = detail::mpi_library();
  int finalized = 0;
  mpi.finalized(&finalized);
  if (!finalized) mpi.finalize();
}
#endif

MpiWorld initialise() {
  MpiWorld w;
  const int launched = mpirun_world_size();
  if (launched == 0) return w;
#ifdef ANOMDIFF_HAVE_MPI
  const detail::MpiLibrary& mpi = detail::mpi_library();
  int initialised = 0;
  mpi.initialized(&initialised);
  if (!initialised) {
    if (mpi.init(nullptr, nullptr) != MPI_SUCCESS) {
      throw std::runtime_error("campaign: MPI_Init failed");
    }
    std::atexit(finalize_mpi);
  }
  w.active = true;
  mpi.comm_rank(mpi.comm_world, &w.rank);
  mpi.comm_size(mpi.comm_world, &w.size);
#else
  if (launched > 1) {
    throw std::invalid_argument(
        "campaign: launched by mpirun with " + std::to_string(launched) +
        " processes, but this anomdiff was built without MPI (OpenMPI not found at configure "
        "time, or -DANOMDIFF_MPI=OFF): every process would run the whole campaign; run it "
        "without mpirun and use CampaignOptions.jobs K");
  }
#endif
  return w;
}

int env_int(const char* name) {
  const char* v = std::getenv(name);
  if (v == nullptr || *v == '\0') return 0;
  char* end = nullptr;
  const long n = std::strtol(v, &end, 10);
  return (end != nullptr && *end == '\0' && n > 0 && n < 1000000) ? static_cast<int>(n) : 0;
}

}  // namespace

bool built_with_mpi() {
#ifdef ANOMDIFF_HAVE_MPI
  return true;
#else
  return false;
#endif
}

int mpirun_world_size() {
  // OpenMPI's mpirun sets OMPI_COMM_WORLD_SIZE; PMIx launchers (srun, prterun) PMIX_SIZE or
  // PMI_SIZE; MPICH's hydra PMI_SIZE.
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMIX_SIZE", "PMI_SIZE"}) {
    if (const int n = env_int(name); n > 0) return n;
  }
  return 0;
}

MpiWorld mpi_world() {
  static const MpiWorld world = initialise();
  return world;
}

long mpi_sum(long value) {
#ifdef ANOMDIFF_HAVE_MPI
  if (mpi_world().active) {
    const detail::MpiLibrary& mpi = detail::mpi_library();
    long total = 0;
    mpi.allreduce(&value, &total, 1, mpi.long_type, mpi.sum, mpi.comm_world);
    return total;
  }
#endif
  return value;
}

}  // namespace anomdiff::validation
