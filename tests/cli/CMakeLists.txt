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
