anomdiff_test_suite(validation
  SOURCES
    report_test.cpp
    qgaussian_cases_test.cpp
    nlde_printed_solution_case_test.cpp
    nlde_claims_cases_test.cpp
    nlde_verification_test.cpp
    stats_verification_test.cpp
    dem_verification_test.cpp
    silo_estimate_test.cpp
    silo_tracks_test.cpp
    window_start_msd_test.cpp
    sensitivity_test.cpp
    silo_velocity_profile_test.cpp
    silo_figures_test.cpp
    silo_claims_test.cpp
    silo_flow_evidence_test.cpp
    validate_test.cpp
    lammps_run_data_test.cpp
  DEPENDS anomdiff::validation nlohmann_json::nlohmann_json)

# The silo campaign (validation/campaign/): spec, run list, merge, refusals (fast, synthetic).
anomdiff_test_suite(campaign
  SOURCES
    campaign_spec_test.cpp
    campaign_merge_test.cpp
    campaign_runner_test.cpp
  DEPENDS anomdiff::validation anomdiff::dem nlohmann_json::nlohmann_json)

# The campaign through the CLI on a tiny spec: --jobs 2 vs 1, no recompute, refusal, resume.
add_test(NAME campaign.jobs_merge_resume
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/campaign_jobs_test.sh $<TARGET_FILE:anomdiff>)
set_tests_properties(campaign.jobs_merge_resume PROPERTIES LABELS unit TIMEOUT 300)

# The MPI path: mpirun -np 2 vs -np 1, merged outputs byte for byte. Registered only when the
# build found MPI (the top CMakeLists.txt says so at configure time otherwise): never a silent
# pass. OpenMPI's own allocations (MPI_Init's, never freed by design) are reported as leaks by
# LeakSanitizer in the asan-ubsan build, so leak detection is off for this test only; ASan's
# memory-error checks and UBSan stay on.
if(ANOMDIFF_HAVE_MPI)
  add_test(NAME campaign.mpi_merge
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/campaign_mpi_test.sh $<TARGET_FILE:anomdiff>
      ${MPIEXEC_EXECUTABLE})
  set_tests_properties(campaign.mpi_merge PROPERTIES LABELS unit TIMEOUT 300
    ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1;OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
endif()

# A campaign made by LAMMPS from `silo --lammps-deck` decks, analysed by `validate --campaign`
# (issue 17, item 5): six LAMMPS runs, about a minute on 2 cores, so under the long label.
add_test(NAME validation.lammps_campaign
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/lammps_campaign_test.sh $<TARGET_FILE:anomdiff>)
set_tests_properties(validation.lammps_campaign PROPERTIES LABELS long TIMEOUT 900)
