# The discrete-element silo (issue: dem). Depends on nothing else of ours but core.
anomdiff_module(dem
  SOURCES
    params.cpp
    time_step.cpp
    particles.cpp
    neighbor_list.cpp
    forces.cpp
    pair_pass.cpp
    drift_pass.cpp
    integrator.cpp
    system.cpp
    floor.cpp
    silo.cpp
    free_surface.cpp
    reinsertion.cpp
    simulation.cpp
    config_json.cpp
    silo_outputs.cpp
    checkpoint.cpp
    run_silo.cpp
    run_start.cpp
    silo_summary.cpp
    summary_json.cpp
    flow_intermittency.cpp
    pile.cpp
    memory_estimate.cpp
    velocity_field_plot.cpp
    velocity_field_average.cpp
    h5md_writer.cpp
    lammps_deck.cpp
    ${CMAKE_CURRENT_BINARY_DIR}/lammps_decks.cpp
  DEPENDS anomdiff::core OpenMP::OpenMP_CXX nlohmann_json::nlohmann_json hwy::hwy
  PACKAGES "OpenMP COMPONENTS CXX" "nlohmann_json 3.10" "hwy"
  PC_REQUIRES nlohmann_json libhwy
  PC_CFLAGS -fopenmp
  PC_LIBS -fopenmp)
# The H5MD writer reaches HDF5 through core's loader (core/detail/hdf5_library.hpp): its headers
# only, no link.
target_include_directories(anomdiff_dem SYSTEM PRIVATE ${ANOMDIFF_HDF5_INCLUDE_DIRS})

# Bit-identical forces on every dispatch target (dem/pair_pass.hpp): no fused multiply-adds
# where the AVX2 and AVX-512 targets would allow them. (-Wno-psabi: GCC's note that 32- and
# 64-byte vector arguments are passed differently since GCC 4.6 concerns no interface here.)
# HWY_SSSE3 is left out: its emulated gathers made the pass slower than the scalar target
# (docs/dem.md "SIMD width"), so a CPU without SSE4.1 runs the scalar code.
set_source_files_properties(pair_pass.cpp drift_pass.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=off;-Wno-psabi"
  COMPILE_DEFINITIONS "HWY_DISABLED_TARGETS=HWY_SSSE3")

# The LAMMPS decks of `silo --lammps-deck` are bench/peers' (the whole-run check against LAMMPS
# runs the same files), embedded as text; editing one reconfigures.
set(deck_dir ${PROJECT_SOURCE_DIR}/bench/peers)
file(READ ${deck_dir}/dem_silo_protocol_prepare.lmp ANOMDIFF_DECK_PREPARE)
file(READ ${deck_dir}/dem_silo_protocol.lmp ANOMDIFF_DECK_DISCHARGE)
file(READ ${deck_dir}/dem_silo_grain.mol ANOMDIFF_DECK_GRAIN)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
  ${deck_dir}/dem_silo_protocol_prepare.lmp ${deck_dir}/dem_silo_protocol.lmp
  ${deck_dir}/dem_silo_grain.mol)
configure_file(lammps_decks.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/lammps_decks.cpp @ONLY)
