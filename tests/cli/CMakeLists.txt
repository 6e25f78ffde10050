# The CLI's exit codes (docs/cli.md), checked on the built executable.
function(anomdiff_cli_test name expected_code)
  add_test(NAME cli.${name}
    COMMAND ${CMAKE_COMMAND} -DEXPECTED=${expected_code} -P
      ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit_code.cmake -- $<TARGET_FILE:anomdiff> ${ARGN})
  set_tests_properties(cli.${name} PROPERTIES LABELS unit)
endfunction()

anomdiff_cli_test(help 0 --help)
anomdiff_cli_test(version 0 --version)
anomdiff_cli_test(subcommand_help 0 qgaussian --help)
anomdiff_cli_test(no_subcommand 2)
anomdiff_cli_test(unknown_subcommand 2 frobnicate)
anomdiff_cli_test(unknown_option 2 qgaussian --frobnicate)
anomdiff_cli_test(non_numeric_value 2 qgaussian --q abc)
anomdiff_cli_test(invalid_q 2 qgaussian --q 3)
anomdiff_cli_test(invalid_scale 2 qgaussian --q 1.5 --scale -1)
anomdiff_cli_test(unwritable_json 4 qgaussian --q 1.5 --json /nonexistent-dir/out.json)
anomdiff_cli_test(qgaussian_runs 0 qgaussian --q 1.5 --unit-variance)
# anomdiff fit (stats; data written by tests/stats/data/make_cli_data.py)
set(_fit_data ${PROJECT_SOURCE_DIR}/tests/stats/data)
anomdiff_cli_test(fit_csv_runs 0 fit ${_fit_data}/brownian.csv)
anomdiff_cli_test(fit_dump_runs 0 fit ${_fit_data}/brownian.dump --dt 0.01 --msd time-averaged)
anomdiff_cli_test(fit_missing_file 4 fit ${_fit_data}/no-such-file.csv)
anomdiff_cli_test(fit_empty_file 2 fit ${_fit_data}/empty.csv)
anomdiff_cli_test(fit_nan 2 fit ${_fit_data}/nan.csv)
anomdiff_cli_test(fit_wrong_columns 2 fit ${_fit_data}/wrong_columns.csv)
anomdiff_cli_test(fit_single_particle 2 fit ${_fit_data}/single_particle.csv)
anomdiff_cli_test(fit_empty_window 2 fit ${_fit_data}/brownian.csv --window 500:600,500:600)
anomdiff_cli_test(fit_bad_msd_kind 2 fit ${_fit_data}/brownian.csv --msd sliding)
anomdiff_cli_test(fit_bad_lags 2 fit ${_fit_data}/brownian.csv --lags 8:2)
anomdiff_cli_test(fit_unwritable_json 4 fit ${_fit_data}/brownian.csv --json /nonexistent-dir/out.json)

# anomdiff nlde (issue 3): bad input -> one line, exit 2.
set(_nlde_data ${PROJECT_SOURCE_DIR}/tests/nlde/data)
anomdiff_cli_test(nlde_runs 0 nlde --nu 2 --t0 1 --t 2 --cells 50)
anomdiff_cli_test(nlde_self_similar_runs 0 nlde --nu 0.5 --t 1e8 --cells 60 --self-similar)
anomdiff_cli_test(nlde_profile_runs 0 nlde --nu 1 --t 2 --cells 40 --profile ${_nlde_data}/profile_triangle.txt)
anomdiff_cli_test(nlde_nu_zero 2 nlde --nu 0)
anomdiff_cli_test(nlde_nu_negative 2 nlde --nu -1)
anomdiff_cli_test(nlde_D_zero 2 nlde --D 0)
anomdiff_cli_test(nlde_t_not_after_t0 2 nlde --t0 1 --t 1)
anomdiff_cli_test(nlde_cells_too_few 2 nlde --cells 2)
anomdiff_cli_test(nlde_nu_nan 2 nlde --nu nan)
anomdiff_cli_test(nlde_t_infinite 2 nlde --t inf)
anomdiff_cli_test(nlde_bad_mesh 2 nlde --mesh hex)
anomdiff_cli_test(nlde_bad_times 2 nlde --t 5 --times 3,2)
anomdiff_cli_test(nlde_profile_negative 2 nlde --profile ${_nlde_data}/profile_negative.txt)
anomdiff_cli_test(nlde_profile_nan 2 nlde --profile ${_nlde_data}/profile_nan.txt)
anomdiff_cli_test(nlde_profile_not_increasing 2 nlde --profile ${_nlde_data}/profile_not_increasing.txt)
anomdiff_cli_test(nlde_profile_missing 4 nlde --profile ${_nlde_data}/no_such_file.txt)
anomdiff_cli_test(nlde_unwritable_csv 4 nlde --csv /nonexistent-dir/out.csv)

# anomdiff validate --campaign on a directory without the silo runs of claims 6-14 (empty, or
# foreign: the docs) is refused in one line, exit 2, before anything runs (issue 11).
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/validate_empty_campaign)
anomdiff_cli_test(validate_empty_campaign 2 validate
  --campaign ${CMAKE_CURRENT_BINARY_DIR}/validate_empty_campaign
  --out ${CMAKE_CURRENT_BINARY_DIR}/validate_empty_report)
anomdiff_cli_test(validate_foreign_campaign 2 validate --campaign ${PROJECT_SOURCE_DIR}/docs
  --out ${CMAKE_CURRENT_BINARY_DIR}/validate_foreign_report)

# The bad-input suite (issue 14): one test per row of bad_input_cases.txt (command, exit code,
# a fragment of the one-line message, paths that must not exist afterwards), each in its own
# empty folder; bad_input_case.sh says what it checks.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/bad_input_cases.txt)
file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/bad_input_cases.txt _bad_input_rows REGEX "^[a-z0-9_]+ *[|]")
foreach(_row IN LISTS _bad_input_rows)
  string(REGEX REPLACE " *[|].*" "" _case "${_row}")
  add_test(NAME cli.bad_input.${_case}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bad_input_case.sh $<TARGET_FILE:anomdiff>
      ${CMAKE_CURRENT_SOURCE_DIR}/bad_input_cases.txt ${_case} ${PROJECT_SOURCE_DIR}
      ${CMAKE_CURRENT_BINARY_DIR}/bad_input)
  set_tests_properties(cli.bad_input.${_case} PROPERTIES LABELS unit TIMEOUT 120)
endforeach()

# The man page (cli/CMakeLists.txt, help2man): built, a roff page with the subcommands and the
# exit codes of anomdiff.h2m.
if(ANOMDIFF_HELP2MAN)
  add_test(NAME cli.man_page
    COMMAND bash -c "set -e; m=$1; grep -q '^.TH ANOMDIFF \"1\"' $m; \
for s in nlde fit msd silo validate campaign sensitivity qgaussian; do grep -q \"$s\" $m; done; \
grep -q '^.SH \"EXIT STATUS\"' $m; grep -q 'numerical failure' $m" _
      ${PROJECT_BINARY_DIR}/cli/anomdiff.1)
  set_tests_properties(cli.man_page PROPERTIES LABELS unit)
endif()

# The flag names of module fields in messages (cli/field_flags.hpp).
anomdiff_test_suite(cli SOURCES field_flags_test.cpp DEPENDS anomdiff_cli_reports)
# fit's huge-page heap (cli/huge_page_heap.hpp), a part of the executable.
target_sources(anomdiff_cli_tests PRIVATE huge_page_heap_test.cpp
  ${PROJECT_SOURCE_DIR}/cli/huge_page_heap.cpp)

# Progress on stderr for the long commands, on a terminal (script(1)) or always, and --quiet
# (issue 15).
add_test(NAME cli.progress_and_quiet
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/progress_test.sh $<TARGET_FILE:anomdiff>
    ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.progress_and_quiet PROPERTIES LABELS unit TIMEOUT 180)

# A thread count above the CPUs warns and changes nothing (cli/option_checks.hpp).
add_test(NAME cli.threads_above_the_cpus_warn
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/threads_warning_test.sh $<TARGET_FILE:anomdiff>)
set_tests_properties(cli.threads_above_the_cpus_warn PROPERTIES LABELS unit TIMEOUT 120)

# The provenance of campaign.json, claims.json and sensitivity.json, end to end, and validate's
# warning without gnuplot (issue 15).
add_test(NAME cli.provenance_validation_json
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/provenance_test.sh $<TARGET_FILE:anomdiff>)
set_tests_properties(cli.provenance_validation_json PROPERTIES LABELS unit TIMEOUT 180)

# HDF5 opened on first use, not linked (core/detail/hdf5_library.hpp): H5MD still written and read.
add_test(NAME cli.hdf5_on_demand
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/hdf5_on_demand_test.sh $<TARGET_FILE:anomdiff>)
set_tests_properties(cli.hdf5_on_demand PROPERTIES LABELS unit TIMEOUT 120)

# `anomdiff msd`: the aging MSD in one streaming pass (stats/streaming_msd.hpp), end to end.
add_test(NAME cli.msd_streamed
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/msd_streamed_test.sh $<TARGET_FILE:anomdiff>)
set_tests_properties(cli.msd_streamed PROPERTIES LABELS unit TIMEOUT 120)
