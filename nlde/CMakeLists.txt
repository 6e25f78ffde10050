anomdiff_module(nlde
  SOURCES
    errors.cpp
    q_exponential.cpp
    q_maps.cpp
    qgaussian.cpp
    qgaussian_sampling.cpp
    portable_random.cpp
  DEPENDS Boost::headers)
