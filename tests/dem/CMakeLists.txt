anomdiff_test_suite(dem
  SOURCES
    one_thread_default.cpp
    params_test.cpp
    contact_test.cpp
    neighbor_list_test.cpp
    collision_test.cpp
    tangential_test.cpp
    silo_test.cpp
    floor_test.cpp
    whole_run_test.cpp
    pair_kernel_test.cpp
    drift_pass_test.cpp
    flow_intermittency_test.cpp
    pile_test.cpp
    silo_outputs_resume_test.cpp
    velocity_field_plot_test.cpp
    memory_estimate_test.cpp
    h5md_writer_test.cpp
  DEPENDS anomdiff::dem anomdiff::validation OpenMP::OpenMP_CXX
    PkgConfig::ANOMDIFF_HDF5)  # h5md_writer_test reads the written file with HDF5 itself

# Checkpoint/restart through the CLI, with kill -9 of a real process (bash + coreutils).
add_test(NAME dem.restart_after_kill9
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/restart_kill9_test.sh $<TARGET_FILE:anomdiff>)
set_tests_properties(dem.restart_after_kill9 PROPERTIES LABELS unit TIMEOUT 300)

# Real silo runs (minutes): excluded from the default test preset.
anomdiff_test_suite(dem_long
  SOURCES flow_rate_test.cpp whole_run_long_test.cpp
  DEPENDS anomdiff::dem OpenMP::OpenMP_CXX nlohmann_json::nlohmann_json
  LABELS long)

# The 5000-grain whole run against LAMMPS on the same protocol (bench/dem_silo_compare, ~40 min
# on 2 cores: 1 seed, LAMMPS from anomdiff's pile): exit 3 if a flow rate disagrees beyond 3
# combined standard errors. The full table (2 seeds, LAMMPS's own preparation) is in
# docs/dem_lammps.md.
add_test(NAME dem.lammps_whole_run
  COMMAND bash -c "work=$(mktemp -d) && trap 'rm -rf $work' EXIT && \
$<TARGET_FILE:dem_silo_compare> ${PROJECT_SOURCE_DIR}/bench/peers $work 5000 40 1 3.8,11,16 \
--lammps-from-pile")
set_tests_properties(dem.lammps_whole_run PROPERTIES LABELS long TIMEOUT 5400)

# A full disk (a file size limit) before and after the first checkpoint, and a cut stream.
add_test(NAME dem.disk_full_resume
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/disk_full_test.sh $<TARGET_FILE:anomdiff>)
set_tests_properties(dem.disk_full_resume PROPERTIES LABELS unit TIMEOUT 300)

# MDAnalysis opens `silo --h5md`'s file without a topology (docs/dem_output_format.md).
add_test(NAME dem.h5md_mdanalysis
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/h5md_mdanalysis_test.py
    $<TARGET_FILE:anomdiff> ${CMAKE_CURRENT_BINARY_DIR}/h5md_mdanalysis)
set_tests_properties(dem.h5md_mdanalysis PROPERTIES LABELS unit)

# `silo --lammps-deck` run by LAMMPS (lmp) on a 150-grain silo, its dump read by `fit` (seconds).
add_test(NAME dem.lammps_deck
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/lammps_deck_test.sh $<TARGET_FILE:anomdiff>)
set_tests_properties(dem.lammps_deck PROPERTIES LABELS unit TIMEOUT 300)
