# The installable package (issue 15, part 1): install + find_package from an outside project,
# pkg-config, and add_subdirectory with only nlde (scripts say what each checks).
add_test(NAME package.find_package
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/find_package_test.sh ${PROJECT_BINARY_DIR}
    ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/find_package ${PROJECT_VERSION}
    "$<$<BOOL:${ANOMDIFF_HAVE_PYTHON}>:${ANOMDIFF_PYTHON_INSTALL_DIR}>"
    "$<$<BOOL:${ANOMDIFF_SANITIZE}>:-fsanitize=address,undefined>")
add_test(NAME package.add_subdirectory_nlde_only
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/add_subdirectory_test.sh ${PROJECT_SOURCE_DIR}
    ${CMAKE_CURRENT_BINARY_DIR}/add_subdirectory)
set_tests_properties(package.find_package package.add_subdirectory_nlde_only
  PROPERTIES LABELS unit TIMEOUT 300)
