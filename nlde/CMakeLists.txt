anomdiff_module(nlde
  SOURCES
    q_exponential.cpp
    q_maps.cpp
    qgaussian.cpp
    qgaussian_sampling.cpp
    barenblatt.cpp
    grid.cpp
    mol_rhs.cpp
    cvode_handle.cpp
    mol_solver.cpp
    nlde_problem.cpp
    richardson.cpp
    nlde_solve.cpp
    accuracy_verdict.cpp
    memory_estimate.cpp
    manufactured_solution.cpp
  DEPENDS anomdiff::core Boost::headers SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared
    SUNDIALS::sunlinsolband_shared SUNDIALS::sunmatrixband_shared
  PACKAGES "SUNDIALS 6.4" "Boost 1.74"
  PC_LIBS -lsundials_cvode -lsundials_nvecserial -lsundials_sunlinsolband
    -lsundials_sunmatrixband)
