# One GoogleTest executable per module (anomdiff_<module>_tests). A test file is named after the
# source it tests where there is one (dem/neighbor_list.hpp: tests/dem/neighbor_list_test.cpp),
# after the behaviour where that spans several sources (collision_test, whole_run_test); the
# headers cite the tests of their claims, and architecture.cited_tests checks that each cited
# file exists.
#
#   anomdiff_test_suite(MODULE SOURCES a_test.cpp ... [DEPENDS targets...] [LABELS ...])
#
# Every test is labelled `unit` unless LABELS says otherwise (`validation`, `long`); the default
# test command excludes `long`.
function(anomdiff_test_suite module)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS;LABELS" ${ARGN})
  if(NOT ARG_LABELS)
    set(ARG_LABELS unit)
  endif()
  # A unit test that hangs (a lost wake-up of core/thread_team.hpp, a deadlock) fails after 15
  # minutes instead of holding CI; the `long` tests set no bound.
  set(timeout "")
  if(ARG_LABELS STREQUAL "unit")
    set(timeout TIMEOUT 900)
  endif()
  set(target anomdiff_${module}_tests)
  add_executable(${target} ${ARG_SOURCES})
  target_link_libraries(${target} PRIVATE anomdiff_build_flags ${ARG_DEPENDS}
    GTest::gtest GTest::gtest_main)
  gtest_discover_tests(${target}
    TEST_PREFIX "${module}."
    PROPERTIES LABELS "${ARG_LABELS}" ${timeout}
    DISCOVERY_MODE PRE_TEST
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endfunction()

anomdiff_test_suite(testing SOURCES testing/near_test.cpp)

# The house rules of docs/architecture.md that a script can check: no function in the modules
# longer than 120 lines, no command-line flag named in a module's string literals.
add_test(NAME architecture.function_lengths
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/function_lengths.py --over 120
    core dem nlde stats validation
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
add_test(NAME architecture.no_flags_in_modules
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/module_flags.py
    core dem nlde stats validation
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
add_test(NAME architecture.cited_tests
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/cited_tests.py
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
add_test(NAME architecture.no_json_in_dem_headers
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/public_json.py dem
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(architecture.function_lengths architecture.no_flags_in_modules
  architecture.cited_tests architecture.no_json_in_dem_headers PROPERTIES LABELS unit)
add_subdirectory(core)
add_subdirectory(nlde)
add_subdirectory(stats)
if(ANOMDIFF_FUZZ)  # declared in stats/
  add_subdirectory(fuzz)
endif()
add_subdirectory(dem)
add_subdirectory(cli)
add_subdirectory(validation)
add_subdirectory(package)
if(ANOMDIFF_HAVE_PYTHON)
  add_subdirectory(python)
endif()
