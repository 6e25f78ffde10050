# A parent project that takes anomdiff by add_subdirectory with ANOMDIFF_NLDE_ONLY=ON (the test
# package.add_subdirectory_nlde_only): configured only; the checks are here and in
# add_subdirectory_test.sh, on the compile commands the parent would run.
cmake_minimum_required(VERSION 3.25)
project(anomdiff_parent LANGUAGES CXX)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

set(ANOMDIFF_NLDE_ONLY ON CACHE BOOL "")
add_subdirectory(${ANOMDIFF_SOURCE_DIR} anomdiff)

add_executable(nlde_example ${ANOMDIFF_SOURCE_DIR}/docs/examples/nlde_example.cpp)
target_link_libraries(nlde_example PRIVATE anomdiff::nlde)

if(NOT "${CMAKE_BUILD_TYPE}" STREQUAL "${EXPECTED_BUILD_TYPE}")
  message(FATAL_ERROR "anomdiff changed the parent's CMAKE_BUILD_TYPE to '${CMAKE_BUILD_TYPE}'")
endif()
foreach(_other stats dem validation)
  if(TARGET anomdiff::${_other})
    message(FATAL_ERROR "ANOMDIFF_NLDE_ONLY=ON defined anomdiff::${_other}")
  endif()
endforeach()
# Packages that only the other modules or the command need must not have been looked for.
foreach(_cached GSL_INCLUDE_DIR CLI11_DIR nlohmann_json_DIR Eigen3_DIR GTest_DIR MPI_CXX_COMPILER)
  if(DEFINED CACHE{${_cached}})
    message(FATAL_ERROR "ANOMDIFF_NLDE_ONLY=ON still searched a package: ${_cached} is cached")
  endif()
endforeach()
message(STATUS "anomdiff_parent: nlde only, build type '${CMAKE_BUILD_TYPE}' kept")
