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

# The settings and JSON reports of fit, msd and nlde, shared with the Python module (python/).
add_library(anomdiff_cli_reports STATIC fit_report.cpp msd_report.cpp nlde_report.cpp
  provenance.cpp field_flags.cpp)
set_target_properties(anomdiff_cli_reports PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(anomdiff_cli_reports
  PUBLIC anomdiff::nlde anomdiff::stats nlohmann_json::nlohmann_json
  PRIVATE anomdiff_build_flags)
target_include_directories(anomdiff_cli_reports PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/generated)

add_executable(anomdiff
  main.cpp
  run_guarded.cpp
  preflight.cpp
  atomic_output.cpp
  qgaussian_command.cpp
  nlde_command.cpp
  fit_command.cpp
  msd_command.cpp
  trajectory_options.cpp
  huge_page_heap.cpp
  silo_command.cpp
  validate_command.cpp
  sensitivity_command.cpp
  campaign_command.cpp)
target_include_directories(anomdiff PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(anomdiff PRIVATE anomdiff_build_flags anomdiff_cli_reports
  anomdiff::nlde anomdiff::stats anomdiff::dem anomdiff::validation
  CLI11::CLI11 nlohmann_json::nlohmann_json)
if(ANOMDIFF_INSTALL)
  install(TARGETS anomdiff RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
endif()

# The man page, generated from `anomdiff --help` and `--version` by help2man at build time
# (Debian help2man) and installed with the binary; without help2man it is left out.
find_program(ANOMDIFF_HELP2MAN help2man)
if(ANOMDIFF_HELP2MAN)
  set(_man ${CMAKE_CURRENT_BINARY_DIR}/anomdiff.1)
  add_custom_command(OUTPUT ${_man}
    COMMAND ${ANOMDIFF_HELP2MAN} --no-info --no-discard-stderr
      --name "verified numerics of anomalous diffusion in granular silo drainage"
      --include ${CMAKE_CURRENT_SOURCE_DIR}/anomdiff.h2m --output ${_man} $<TARGET_FILE:anomdiff>
    DEPENDS anomdiff ${CMAKE_CURRENT_SOURCE_DIR}/anomdiff.h2m
    COMMENT "help2man: anomdiff.1" VERBATIM)
  add_custom_target(anomdiff_man ALL DEPENDS ${_man})
  if(ANOMDIFF_INSTALL)
    install(FILES ${_man} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1 COMPONENT runtime)
  endif()
else()
  message(STATUS "anomdiff: help2man not found (install help2man): no man page")
endif()
