anomdiff_test_suite(stats
  SOURCES
    kolmogorov_smirnov_test.cpp
  DEPENDS anomdiff::stats Boost::headers)
