# The Python module's tests (python/, docs/python.md), run with /usr/bin/python3 -m pytest on
# the build tree's package (the one documented PYTHONPATH), beside the command they compare with.
add_test(NAME python.pytest
  COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(python.pytest PROPERTIES LABELS unit TIMEOUT 600
  ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;ANOMDIFF=$<TARGET_FILE:anomdiff>")
