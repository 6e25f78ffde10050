# Example programs from docs/: each must build, and runs as a test.

add_executable(nlde_example nlde_example.cpp)
target_link_libraries(nlde_example PRIVATE anomdiff_build_flags anomdiff::nlde)
add_test(NAME docs.nlde_example COMMAND nlde_example)
set_tests_properties(docs.nlde_example PROPERTIES LABELS unit)
