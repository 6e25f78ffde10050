anomdiff_test_suite(nlde
  SOURCES
    q_exponential_test.cpp
    q_maps_test.cpp
    qgaussian_test.cpp
    qgaussian_quadrature_test.cpp
    qgaussian_near_one_test.cpp
    qgaussian_sampling_test.cpp
  DEPENDS anomdiff::nlde anomdiff::stats GSL::gsl Boost::headers)
