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
    flow_intermittency_test.cpp
    pile_test.cpp
  DEPENDS anomdiff::dem anomdiff::validation OpenMP::OpenMP_CXX)

# Checkpoint/restart through the CLI, with kill -9 of a real process (bash + coreutils).
add_test(NAME dem.restart_after_kill9
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/restart_kill9_test.sh $<TARGET_FILE:anomdiff>)
set_tests_properties(dem.restart_after_kill9 PROPERTIES LABELS unit TIMEOUT 300)

# Real silo runs (minutes): excluded from the default test preset.
anomdiff_test_suite(dem_long
  SOURCES flow_rate_test.cpp whole_run_long_test.cpp
  DEPENDS anomdiff::dem OpenMP::OpenMP_CXX nlohmann_json::nlohmann_json
  LABELS long)
