cmake_minimum_required(VERSION 3.25)
project(anomdiff VERSION 0.1.0 LANGUAGES CXX
  DESCRIPTION "Verified numerics of anomalous diffusion in granular flow")

# The standard is set for this directory and below only; consumers get C++20 through the
# targets' cxx_std_20 usage requirement. The build type is ours to choose only when anomdiff is
# the top-level project: a parent project's CMAKE_BUILD_TYPE is left alone.
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(PROJECT_IS_TOP_LEVEL)
  set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
  if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
  endif()
endif()

option(ANOMDIFF_WERROR "Treat compiler warnings as errors" ON)
option(ANOMDIFF_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# Which parts to build (docs/consuming.md). A parent project that wants only the NLDE solver sets
# ANOMDIFF_NLDE_ONLY=ON and needs only SUNDIALS and Boost.Math.
option(ANOMDIFF_NLDE_ONLY "Build only anomdiff::nlde (SUNDIALS and Boost.Math)" OFF)
option(ANOMDIFF_BUILD_STATS "Build anomdiff::stats (adds GSL, FFTW, Eigen)" ON)
option(ANOMDIFF_BUILD_DEM "Build anomdiff::dem (OpenMP, nlohmann_json)" ON)
option(ANOMDIFF_BUILD_VALIDATION "Build anomdiff::validation (needs stats and dem)" ON)
option(ANOMDIFF_BUILD_CLI "Build the anomdiff command (needs every module, CLI11)"
  ${PROJECT_IS_TOP_LEVEL})
option(ANOMDIFF_BUILD_TESTS "Build the GoogleTest suites (needs the command)"
  ${PROJECT_IS_TOP_LEVEL})
option(ANOMDIFF_BUILD_BENCH "Build the benchmarks (needs every module)" ${PROJECT_IS_TOP_LEVEL})
option(ANOMDIFF_INSTALL "Generate the install rules (targets, headers, CMake package, .pc)" ON)
# The Python module (python/, pybind11): built when pybind11 is found (AUTO), so that a machine
# without it still builds the C++; ON makes pybind11 required. Needs stats and the command.
set(ANOMDIFF_PYTHON AUTO CACHE STRING "Build the Python module (pybind11): AUTO, ON or OFF")
set_property(CACHE ANOMDIFF_PYTHON PROPERTY STRINGS AUTO ON OFF)
if(ANOMDIFF_NLDE_ONLY)
  foreach(_part STATS DEM VALIDATION CLI TESTS BENCH)
    set(ANOMDIFF_BUILD_${_part} OFF)
  endforeach()
endif()
if(ANOMDIFF_BUILD_VALIDATION AND NOT (ANOMDIFF_BUILD_STATS AND ANOMDIFF_BUILD_DEM))
  message(FATAL_ERROR "anomdiff: ANOMDIFF_BUILD_VALIDATION needs ANOMDIFF_BUILD_STATS and "
    "ANOMDIFF_BUILD_DEM")
endif()
foreach(_part CLI TESTS BENCH)
  if(ANOMDIFF_BUILD_${_part} AND NOT ANOMDIFF_BUILD_VALIDATION)
    message(FATAL_ERROR "anomdiff: ANOMDIFF_BUILD_${_part} needs every module "
      "(ANOMDIFF_BUILD_VALIDATION, ANOMDIFF_BUILD_STATS, ANOMDIFF_BUILD_DEM)")
  endif()
endforeach()
if(ANOMDIFF_BUILD_TESTS AND NOT ANOMDIFF_BUILD_CLI)
  message(FATAL_ERROR "anomdiff: ANOMDIFF_BUILD_TESTS needs ANOMDIFF_BUILD_CLI")
endif()

# --- dependencies: each through its own CMake package, GSL through CMake's Find module; each
# found only when a part that needs it is built (the package's config repeats this list) -----
find_package(SUNDIALS 6.4 REQUIRED)
find_package(Boost 1.74 REQUIRED)
if(ANOMDIFF_BUILD_STATS)
  find_package(Eigen3 3.4 REQUIRED NO_MODULE)
  find_package(GSL REQUIRED)
  find_package(Threads REQUIRED)
  find_package(ZLIB REQUIRED)  # gzip-compressed trajectories (stats/input_source.hpp)
endif()
if(ANOMDIFF_BUILD_STATS OR ANOMDIFF_BUILD_DEM)
  # Google Highway: run-time SIMD dispatch of dem's pair pass and of stats' q likelihood
  find_package(hwy REQUIRED)
endif()
if(ANOMDIFF_BUILD_STATS OR ANOMDIFF_BUILD_DEM)
  # HDF5 for H5MD trajectories (stats/h5md_reader.hpp, dem/h5md_writer.hpp), through
  # pkg-config: FindHDF5 needs a C compiler, and this project is C++ only.
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(ANOMDIFF_HDF5 REQUIRED IMPORTED_TARGET GLOBAL hdf5)
endif()
if(ANOMDIFF_BUILD_DEM)
  find_package(nlohmann_json 3.10 REQUIRED)
  find_package(OpenMP REQUIRED COMPONENTS CXX)
endif()
if(ANOMDIFF_BUILD_CLI)
  find_package(CLI11 REQUIRED)
endif()
set(ANOMDIFF_HAVE_PYTHON OFF)
if(ANOMDIFF_SANITIZE AND ANOMDIFF_PYTHON STREQUAL "AUTO")
  # An ASan-instrumented extension cannot be loaded by an uninstrumented python3 (the ASan
  # runtime must come first): the sanitizer build checks the C++ only.
  message(STATUS "anomdiff: ANOMDIFF_SANITIZE: no Python module (python3 is not instrumented)")
elseif(ANOMDIFF_BUILD_CLI AND NOT ANOMDIFF_PYTHON STREQUAL "OFF")
  # /usr/bin/python3, the interpreter the project's Python runs on (docs/python.md)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python of the module and its tests")
  set(PYBIND11_FINDPYTHON ON)
  if(ANOMDIFF_PYTHON STREQUAL "ON")
    find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
    find_package(pybind11 2.6 CONFIG REQUIRED)
  else()
    find_package(Python3 COMPONENTS Interpreter Development.Module)
    find_package(pybind11 2.6 CONFIG QUIET)
  endif()
  if(Python3_FOUND AND pybind11_FOUND)
    set(ANOMDIFF_HAVE_PYTHON ON)
    message(STATUS "anomdiff: Python module with pybind11 ${pybind11_VERSION} for "
      "${Python3_EXECUTABLE} (PYTHONPATH=${PROJECT_BINARY_DIR}/python)")
  else()
    message(STATUS "anomdiff: pybind11 not found (install pybind11-dev python3-pybind11): no "
      "Python module, its tests are NOT registered")
  endif()
endif()
# MPI for `anomdiff campaign` under mpirun (validation/campaign/campaign_mpi.cpp); without it the
# campaign spreads its runs over local processes and the MPI test is not registered.
set(ANOMDIFF_MPI AUTO CACHE STRING "Build the campaign with MPI (OpenMPI): AUTO, ON or OFF")
set_property(CACHE ANOMDIFF_MPI PROPERTY STRINGS AUTO ON OFF)
set(ANOMDIFF_HAVE_MPI OFF)
if(NOT ANOMDIFF_BUILD_VALIDATION)
  # the campaign is part of validation: nothing to look for
elseif(ANOMDIFF_MPI STREQUAL "OFF")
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
# Our own sources, tests and tools include each other from the repository root ("nlde/grid.hpp",
# "tests/testing/near.hpp"); this interface library is linked PRIVATE (build interface only), so
# neither the warnings, -Werror nor the root reach a consumer.
target_include_directories(anomdiff_build_flags INTERFACE ${PROJECT_SOURCE_DIR})

include(GNUInstallDirs)
list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(anomdiff_module)  # anomdiff_module(NAME SOURCES ... DEPENDS ...) -> anomdiff::NAME

add_subdirectory(core)
add_subdirectory(nlde)
if(ANOMDIFF_BUILD_STATS)
  add_subdirectory(stats)
endif()
if(ANOMDIFF_BUILD_DEM)
  add_subdirectory(dem)
endif()
if(ANOMDIFF_BUILD_VALIDATION)
  add_subdirectory(validation)
endif()
if(ANOMDIFF_BUILD_CLI)
  add_subdirectory(cli)
endif()
if(ANOMDIFF_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(ANOMDIFF_HAVE_PYTHON)
  add_subdirectory(python)
endif()
if(ANOMDIFF_INSTALL)
  include(anomdiff_package)  # anomdiffConfig.cmake, version file, .pc files
endif()

if(ANOMDIFF_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
  add_subdirectory(docs/examples)
endif()
