anomdiff_test_suite(core
  SOURCES
    atomic_file_test.cpp
    gnuplot_runner_test.cpp
    number_parsing_test.cpp
    text_rows_test.cpp
    thread_count_test.cpp
    thread_team_test.cpp
  DEPENDS anomdiff::core)
if(ANOMDIFF_HDF5_FOUND)
  # The HDF5 loader's test uses the library's own macros too, so it links HDF5 itself.
  target_sources(anomdiff_core_tests PRIVATE hdf5_library_test.cpp)
  target_link_libraries(anomdiff_core_tests PRIVATE PkgConfig::ANOMDIFF_HDF5)
endif()
