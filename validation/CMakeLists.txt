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
    cases/stats_verification.cpp
    cases/dem_verification.cpp
    reference/two_disk_collision.cpp
    reference/random_packing.cpp
  DEPENDS anomdiff::nlde anomdiff::stats anomdiff::dem GSL::gsl Boost::headers
    nlohmann_json::nlohmann_json)
