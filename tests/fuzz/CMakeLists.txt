# libFuzzer targets of the checkpoint/pile reader and the NLDE --profile reader (issue 14);
# configured only with -DANOMDIFF_FUZZ=ON and clang (scripts/fuzz.sh does both and runs each
# for a fixed budget). make_checkpoint_seed writes the checkpoint target's seed corpus.
add_executable(fuzz_checkpoint checkpoint_fuzzer.cpp)
target_link_libraries(fuzz_checkpoint PRIVATE anomdiff::dem)
target_link_options(fuzz_checkpoint PRIVATE -fsanitize=fuzzer)

add_executable(make_checkpoint_seed make_checkpoint_seed.cpp)
target_link_libraries(make_checkpoint_seed PRIVATE anomdiff::dem)

add_executable(fuzz_nlde_profile nlde_profile_fuzzer.cpp ${PROJECT_SOURCE_DIR}/cli/atomic_output.cpp)
target_include_directories(fuzz_nlde_profile PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(fuzz_nlde_profile PRIVATE anomdiff::nlde anomdiff::stats anomdiff::dem CLI11::CLI11
  nlohmann_json::nlohmann_json)
target_link_options(fuzz_nlde_profile PRIVATE -fsanitize=fuzzer)
