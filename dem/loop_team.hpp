// The threads of dem's parallel loops: the calling thread's team (core/thread_team.hpp: waits
// that spin before they block, whatever OMP_WAIT_POLICY says) of omp_get_max_threads() threads,
// the count that the commands' --threads sets through omp_set_num_threads. Every parallel loop
// of a step runs on it, so that no OpenMP team exists beside it to compete for the cores (an
// OpenMP thread under OMP_WAIT_POLICY=ACTIVE spins on its core after each region).
#pragma once

#include <omp.h>

#include "core/thread_team.hpp"

namespace anomdiff::dem {

[[nodiscard]] inline core::ThreadTeam& loop_team() {
  return core::thread_team(omp_get_max_threads());
}

}  // namespace anomdiff::dem
