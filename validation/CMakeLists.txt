# The verification and validation suite (issue: validation). May use every module.
anomdiff_module(validation
  SOURCES
    verdict.cpp
    check.cpp
    report.cpp
    validate.cpp
    cases/qgaussian_cases.cpp
    cases/nlde_printed_solution_case.cpp
    cases/nlde_claims_cases.cpp
    cases/nlde_verification.cpp
    campaign/campaign_spec.cpp
    campaign/campaign_mpi.cpp
    campaign/mpi_library.cpp
    campaign/campaign_merge.cpp
    campaign/campaign_runner.cpp
    cases/silo_run_data.cpp
    cases/lammps_run_data.cpp
    cases/silo_tracks.cpp
    cases/window_start_msd.cpp
    cases/silo_readings.cpp
    sensitivity.cpp
    cases/silo_estimate.cpp
    cases/silo_velocity_profile.cpp
    cases/silo_evidence.cpp
    cases/silo_flow_evidence.cpp
    cases/silo_claims.cpp
    figures/gnuplot_figure.cpp
    figures/silo_figures.cpp
    cases/stats_verification.cpp
    cases/dem_verification.cpp
    reference/two_disk_collision.cpp
    reference/random_packing.cpp
  DEPENDS anomdiff::core anomdiff::nlde anomdiff::stats anomdiff::dem GSL::gsl Boost::headers
    nlohmann_json::nlohmann_json
  PACKAGES "GSL" "Boost 1.74" "nlohmann_json 3.10"
  PC_REQUIRES gsl nlohmann_json)
# The campaign's MPI path (validation/campaign/campaign_mpi.cpp), when the build found MPI:
# MPI's headers only, and the library's soname and file for dlopen
# (validation/campaign/mpi_library.hpp, why: there). Nothing links MPI.
if(ANOMDIFF_HAVE_MPI)
  file(REAL_PATH "${MPI_mpi_LIBRARY}" mpi_file)
  get_filename_component(mpi_name "${mpi_file}" NAME)
  if(NOT mpi_name MATCHES "^(lib.+\\.so\\.[0-9]+)")
    message(FATAL_ERROR "MPI: cannot tell the soname of ${mpi_file}")
  endif()
  set_source_files_properties(campaign/campaign_mpi.cpp campaign/mpi_library.cpp PROPERTIES
    COMPILE_DEFINITIONS "ANOMDIFF_HAVE_MPI;ANOMDIFF_MPI_SONAME=\"${CMAKE_MATCH_1}\";ANOMDIFF_MPI_PATH=\"${mpi_file}\"")
  target_include_directories(anomdiff_validation SYSTEM PRIVATE ${MPI_CXX_INCLUDE_DIRS}
    ${MPI_C_INCLUDE_DIRS})
  target_link_libraries(anomdiff_validation PRIVATE ${CMAKE_DL_LIBS})
endif()
