anomdiff_test_suite(nlde
  SOURCES
    q_exponential_test.cpp
    q_maps_test.cpp
    qgaussian_test.cpp
    qgaussian_quadrature_test.cpp
    qgaussian_near_one_test.cpp
    qgaussian_sampling_test.cpp
    barenblatt_test.cpp
    grid_test.cpp
    mol_rhs_test.cpp
    mol_solver_test.cpp
    nlde_convergence_test.cpp
    nlde_gamma_test.cpp
    nlde_shape_test.cpp
    self_similar_test.cpp
    richardson_test.cpp
    accuracy_test.cpp
    accuracy_verdict_test.cpp
    memory_estimate_test.cpp
  DEPENDS anomdiff::nlde anomdiff::stats GSL::gsl Boost::headers)

# Heavier convergence sweeps (minutes): `ctest -L long`.
anomdiff_test_suite(nlde_long
  SOURCES
    nlde_porous_order_test.cpp
  DEPENDS anomdiff::nlde
  LABELS long)

# `anomdiff nlde` leaves no output file on bad input and writes CSV/JSON/PNG on good input.
add_test(NAME nlde.cli_no_output_left
  COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:anomdiff>
    -DWORKDIR=${CMAKE_CURRENT_BINARY_DIR}/cli_no_output_left
    -DDATA=${CMAKE_CURRENT_SOURCE_DIR}/data -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_no_output_left.cmake)
set_tests_properties(nlde.cli_no_output_left PROPERTIES LABELS unit)
