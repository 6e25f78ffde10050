# Benchmarks: each runs ours and the named peer on the same work and prints the ratio.
add_executable(dem_two_disk_lammps dem_two_disk_lammps.cpp)
target_link_libraries(dem_two_disk_lammps PRIVATE anomdiff_build_flags anomdiff::dem)

add_executable(dem_silo_bench dem_silo_bench.cpp)
target_link_libraries(dem_silo_bench PRIVATE anomdiff_build_flags anomdiff::dem)

# Whole-run verification against LAMMPS on the same protocol (docs/dem_lammps.md):
# dem_silo_compare bench/peers WORKDIR [GRAINS] [TIME] [SEEDS] [ORIFICES].
add_executable(dem_silo_compare dem_silo_compare.cpp)
target_link_libraries(dem_silo_compare PRIVATE anomdiff_build_flags anomdiff::dem)

add_executable(stats_bench stats_bench.cpp)
target_link_libraries(stats_bench PRIVATE anomdiff_build_flags anomdiff::stats)

# NLDE work-precision vs scipy (bench/peers/nlde_scipy.py) and cost growth; run from the repo
# root: build/<dir>/bench/nlde_bench workprecision | scaling.
add_executable(nlde_bench nlde_bench.cpp)
target_link_libraries(nlde_bench PRIVATE anomdiff_build_flags anomdiff::nlde)

# anomdiff-only quick timing of the silo discharge steps, with a state hash (bit-identity).
add_executable(dem_step_bench dem_step_bench.cpp)
target_link_libraries(dem_step_bench PRIVATE anomdiff_build_flags anomdiff::dem)
# A diagnostic, not a comparison: the cache-line round trip between two CPUs (docs/dem.md).
add_executable(core_to_core_latency core_to_core_latency.cpp)
target_link_libraries(core_to_core_latency PRIVATE anomdiff_build_flags Threads::Threads)
# A diagnostic: the cost of a first touch of fresh memory on this machine (docs/stats.md).
add_executable(first_touch first_touch.cpp)
target_link_libraries(first_touch PRIVATE anomdiff_build_flags)
# A diagnostic: how long a blocked thread takes to wake here (docs/dem.md, docs/stats.md).
add_executable(wake_latency wake_latency.cpp)
target_link_libraries(wake_latency PRIVATE anomdiff_build_flags Threads::Threads)
# A diagnostic: how the force loop's static schedule splits a silo's grains between threads.
add_executable(dem_thread_split dem_thread_split.cpp)
target_link_libraries(dem_thread_split PRIVATE anomdiff_build_flags anomdiff::dem)
