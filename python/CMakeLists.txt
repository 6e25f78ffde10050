# The Python module `anomdiff` (docs/python.md): the pybind11 extension anomdiff._anomdiff and
# the package around it, laid out in the build tree as it is installed, so that one
#   PYTHONPATH=build/<preset>/python
# imports it from the tree; `cmake --install` puts it into PREFIX/${ANOMDIFF_PYTHON_INSTALL_DIR}.
set(ANOMDIFF_PYTHON_DIR ${PROJECT_BINARY_DIR}/python)
set(_package_dir ${ANOMDIFF_PYTHON_DIR}/anomdiff)
file(MAKE_DIRECTORY ${_package_dir})

pybind11_add_module(anomdiff_python MODULE
  bindings/module.cpp
  bindings/fit_binding.cpp
  bindings/msd_binding.cpp
  bindings/nlde_binding.cpp
  bindings/qgaussian_binding.cpp)
set_target_properties(anomdiff_python PROPERTIES
  OUTPUT_NAME _anomdiff LIBRARY_OUTPUT_DIRECTORY ${_package_dir})
target_include_directories(anomdiff_python PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(anomdiff_python PRIVATE anomdiff_build_flags anomdiff_cli_reports
  anomdiff::stats anomdiff::nlde)

# The pure-Python files: linked into the build tree (an edit needs no rebuild), copied on install.
set(_python_files __init__.py nlde.py qgaussian.py)
foreach(_file IN LISTS _python_files)
  if(NOT EXISTS ${_package_dir}/${_file})
    file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/anomdiff/${_file} ${_package_dir}/${_file}
      SYMBOLIC)
  endif()
endforeach()

if(ANOMDIFF_INSTALL)
  # The interpreter's own layout for a prefix (sysconfig's posix_prefix scheme).
  execute_process(COMMAND ${Python3_EXECUTABLE} -c
    "import sysconfig; print(sysconfig.get_path('platlib', 'posix_prefix', vars={'platbase': '.', 'base': '.'})[2:])"
    OUTPUT_VARIABLE _site OUTPUT_STRIP_TRAILING_WHITESPACE)
  set(ANOMDIFF_PYTHON_INSTALL_DIR "${_site}" CACHE STRING
    "Where cmake --install puts the Python package, relative to the prefix")
  install(TARGETS anomdiff_python LIBRARY
    DESTINATION ${ANOMDIFF_PYTHON_INSTALL_DIR}/anomdiff COMPONENT python)
  list(TRANSFORM _python_files PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/anomdiff/)
  install(FILES ${_python_files} DESTINATION ${ANOMDIFF_PYTHON_INSTALL_DIR}/anomdiff
    COMPONENT python)
endif()
