anomdiff_test_suite(validation
  SOURCES
    report_test.cpp
    qgaussian_cases_test.cpp
  DEPENDS anomdiff::validation nlohmann_json::nlohmann_json)
