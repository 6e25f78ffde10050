find_package(Git QUIET)
set(ANOMDIFF_GIT_COMMIT "unknown")
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --short=12 HEAD
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    OUTPUT_VARIABLE _commit OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE _rc)
  if(_rc EQUAL 0 AND _commit)
    set(ANOMDIFF_GIT_COMMIT "${_commit}")
  endif()
endif()
set(ANOMDIFF_BUILD_TYPE "${CMAKE_BUILD_TYPE}")
if(ANOMDIFF_SANITIZE)
  string(APPEND ANOMDIFF_BUILD_TYPE "+asan+ubsan")
endif()
configure_file(version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/cli/version.hpp @ONLY)

add_executable(anomdiff
  main.cpp
  run_guarded.cpp
  preflight.cpp
  atomic_output.cpp
  qgaussian_command.cpp
  nlde_command.cpp
  fit_command.cpp
  silo_command.cpp
  validate_command.cpp
  sensitivity_command.cpp
  campaign_command.cpp)
target_include_directories(anomdiff PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(anomdiff PRIVATE
  anomdiff::nlde anomdiff::stats anomdiff::dem anomdiff::validation
  CLI11::CLI11 nlohmann_json::nlohmann_json)
