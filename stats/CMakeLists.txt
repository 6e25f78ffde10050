anomdiff_module(stats
  SOURCES
    kolmogorov_smirnov.cpp
  DEPENDS anomdiff::nlde)
