anomdiff_test_suite(validation
  SOURCES
    report_test.cpp
    qgaussian_cases_test.cpp
    nlde_printed_solution_case_test.cpp
    nlde_claims_cases_test.cpp
    nlde_verification_test.cpp
    stats_verification_test.cpp
    dem_verification_test.cpp
  DEPENDS anomdiff::validation nlohmann_json::nlohmann_json)
