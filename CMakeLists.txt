cmake_minimum_required(VERSION 3.25)
project(anomdiff VERSION 0.1.0 LANGUAGES CXX
  DESCRIPTION "Verified numerics of anomalous diffusion in granular flow")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(ANOMDIFF_WERROR "Treat compiler warnings as errors" ON)
option(ANOMDIFF_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ANOMDIFF_BUILD_TESTS "Build the GoogleTest suites" ON)

# --- dependencies: each through its own CMake package, GSL through CMake's Find module ---------
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(SUNDIALS 6.4 REQUIRED)
find_package(GSL REQUIRED)
find_package(Boost 1.74 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(Threads REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
# MPI for `anomdiff campaign` under mpirun (validation/campaign/campaign_mpi.cpp); without it the
# campaign spreads its runs over local processes and the MPI test is not registered.
set(ANOMDIFF_MPI AUTO CACHE STRING "Build the campaign with MPI (OpenMPI): AUTO, ON or OFF")
set_property(CACHE ANOMDIFF_MPI PROPERTY STRINGS AUTO ON OFF)
set(ANOMDIFF_HAVE_MPI OFF)
if(ANOMDIFF_MPI STREQUAL "OFF")
  message(STATUS "anomdiff: ANOMDIFF_MPI=OFF: campaign without MPI; the MPI test is not registered")
else()
  set(MPI_CXX_SKIP_MPICXX ON)  # the C API only (OpenMPI's C++ bindings warn under -Wextra)
  if(ANOMDIFF_MPI STREQUAL "ON")
    find_package(MPI REQUIRED COMPONENTS CXX)
  else()
    find_package(MPI COMPONENTS CXX)
  endif()
  if(MPI_CXX_FOUND AND MPIEXEC_EXECUTABLE)
    set(ANOMDIFF_HAVE_MPI ON)
    message(STATUS "anomdiff: campaign built with MPI ${MPI_CXX_VERSION} (${MPIEXEC_EXECUTABLE})")
  else()
    message(STATUS "anomdiff: MPI not found (install libopenmpi-dev openmpi-bin): campaign "
      "without MPI; the MPI test campaign.mpi_merge is NOT registered")
  endif()
endif()

# --- warnings and sanitizers, applied to every target of ours through one interface library ---
add_library(anomdiff_build_flags INTERFACE)
target_compile_options(anomdiff_build_flags INTERFACE -Wall -Wextra -Wpedantic
  $<$<BOOL:${ANOMDIFF_WERROR}>:-Werror>)
if(ANOMDIFF_SANITIZE)
  target_compile_options(anomdiff_build_flags INTERFACE
    -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(anomdiff_build_flags INTERFACE -fsanitize=address,undefined)
endif()
# Every module's sources include each other as "nlde/qgaussian.hpp": the root is the include root.
target_include_directories(anomdiff_build_flags INTERFACE ${PROJECT_SOURCE_DIR})

# anomdiff_module(NAME SOURCES... [DEPENDS targets...]) defines anomdiff::NAME.
function(anomdiff_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS" ${ARGN})
  if(ARG_SOURCES)
    add_library(anomdiff_${name} ${ARG_SOURCES})
    target_link_libraries(anomdiff_${name} PUBLIC anomdiff_build_flags ${ARG_DEPENDS})
  else()  # a module that has no compiled sources yet
    add_library(anomdiff_${name} INTERFACE)
    target_link_libraries(anomdiff_${name} INTERFACE anomdiff_build_flags ${ARG_DEPENDS})
  endif()
  add_library(anomdiff::${name} ALIAS anomdiff_${name})
endfunction()

add_subdirectory(nlde)
add_subdirectory(stats)
add_subdirectory(dem)
add_subdirectory(validation)
add_subdirectory(cli)
add_subdirectory(bench)

if(ANOMDIFF_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
  add_subdirectory(docs/examples)
endif()
