# What every module needs and none owns (docs/architecture.md): the error types the CLI maps to
# exit codes, the portable random variates, the SIGINT/SIGTERM scopes, the atomic file writer,
# the one gnuplot runner, locale-independent number parsing, the thread count and a thread team
# (core/thread_team.hpp), the opening of shared libraries at run time (HDF5, MPI:
# core/detail/shared_library.hpp). Depends on nothing.
anomdiff_module(core
  SOURCES
    errors.cpp
    portable_random.cpp
    stop_signals.cpp
    atomic_file.cpp
    gnuplot_runner.cpp
    number_parsing.cpp
    shared_library.cpp
    thread_team.cpp)

# HDF5, opened on first use by core/detail/hdf5_library.hpp (why: there): its headers only, and
# the library's soname and file for dlopen, from the library pkg-config found.
if(ANOMDIFF_HDF5_FOUND)
  target_sources(anomdiff_core PRIVATE hdf5_library.cpp)
  target_include_directories(anomdiff_core SYSTEM PRIVATE ${ANOMDIFF_HDF5_INCLUDE_DIRS})
  find_library(ANOMDIFF_HDF5_LIBRARY NAMES hdf5 HINTS ${ANOMDIFF_HDF5_LIBRARY_DIRS} NO_DEFAULT_PATH)
  file(REAL_PATH "${ANOMDIFF_HDF5_LIBRARY}" hdf5_file)
  get_filename_component(hdf5_name "${hdf5_file}" NAME)
  if(NOT hdf5_name MATCHES "^(lib.+\\.so\\.[0-9]+)")
    message(FATAL_ERROR "HDF5: cannot tell the soname of ${hdf5_file}")
  endif()
  target_compile_definitions(anomdiff_core PRIVATE ANOMDIFF_HDF5_SONAME="${CMAKE_MATCH_1}"
    ANOMDIFF_HDF5_PATH="${hdf5_file}")
endif()
