# cmake -DPROGRAM=anomdiff -DWORKDIR=dir -P cli_no_output_left.cmake
# Bad input to `anomdiff nlde` must exit 2 and leave none of the requested output files (nor
# temporaries) behind; good input must write all three (CSV with the t,x,p,p_exact header).
file(REMOVE_RECURSE "${WORKDIR}")
file(MAKE_DIRECTORY "${WORKDIR}")
foreach(bad "--nu;0" "--t;0.5" "--cells;2" "--D;nan" "--profile;${DATA}/profile_negative.txt")
  execute_process(COMMAND ${PROGRAM} nlde ${bad} --csv ${WORKDIR}/o.csv --json ${WORKDIR}/o.json
                          --plot ${WORKDIR}/o.png RESULT_VARIABLE code ERROR_VARIABLE err)
  if(NOT code EQUAL 2)
    message(FATAL_ERROR "'${bad}': expected exit code 2, got ${code}: ${err}")
  endif()
  file(GLOB left "${WORKDIR}/*")
  if(left)
    message(FATAL_ERROR "'${bad}': files left behind: ${left}")
  endif()
endforeach()
execute_process(COMMAND ${PROGRAM} nlde --nu 2 --t 3 --cells 40 --csv ${WORKDIR}/o.csv
                        --json ${WORKDIR}/o.json --plot ${WORKDIR}/o.png RESULT_VARIABLE code
                        OUTPUT_QUIET ERROR_VARIABLE err)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "good run failed with ${code}: ${err}")
endif()
file(GLOB left "${WORKDIR}/*")
list(LENGTH left count)
if(NOT count EQUAL 3)
  message(FATAL_ERROR "expected exactly o.csv, o.json, o.png; found ${left}")
endif()
file(STRINGS "${WORKDIR}/o.csv" header LIMIT_COUNT 1)
if(NOT header STREQUAL "t,x,p,p_exact")
  message(FATAL_ERROR "CSV header is '${header}'")
endif()
file(READ "${WORKDIR}/o.json" json)
foreach(key nu q D t0 t cells mass_initial mass_final error_l1 error_linf gamma_measured
            gamma_exact steps rhs_evals wall_seconds)
  string(JSON value ERROR_VARIABLE missing GET "${json}" ${key})
  if(missing)
    message(FATAL_ERROR "JSON lacks '${key}'")
  endif()
endforeach()
