anomdiff_test_suite(core
  SOURCES
    atomic_file_test.cpp
    gnuplot_runner_test.cpp
    number_parsing_test.cpp
    thread_count_test.cpp
  DEPENDS anomdiff::core)
