# The installed CMake package and pkg-config files, from what each anomdiff_module() declared.
#
#   find_package(anomdiff 0.1 CONFIG REQUIRED COMPONENTS nlde)   ->  anomdiff::nlde
#
# A component brings the components it uses (stats brings nlde; validation brings nlde, stats,
# dem) and finds only the packages those need: nlde needs SUNDIALS and Boost.Math alone. No
# components named means every component that was built. docs/consuming.md has the details.
include(CMakePackageConfigHelpers)

set(_pkg_dir ${CMAKE_INSTALL_LIBDIR}/cmake/anomdiff)
get_property(_modules GLOBAL PROPERTY ANOMDIFF_MODULES)

# Each module's transitive anomdiff dependencies; modules are defined after what they use.
set(ANOMDIFF_CONFIG_COMPONENTS "")
foreach(_m IN LISTS _modules)
  get_property(_uses GLOBAL PROPERTY ANOMDIFF_MODULE_USES_${_m})
  set(_closure_${_m} "")
  foreach(_u IN LISTS _uses)
    list(APPEND _closure_${_m} ${_closure_${_u}} ${_u})
  endforeach()
  list(REMOVE_DUPLICATES _closure_${_m})
  get_property(_packages GLOBAL PROPERTY ANOMDIFF_MODULE_PACKAGES_${_m})
  string(APPEND ANOMDIFF_CONFIG_COMPONENTS
    "set(_anomdiff_uses_${_m} ${_closure_${_m}})\n"
    "macro(_anomdiff_find_${_m})\n")
  foreach(_p IN LISTS _packages)
    if(_p MATCHES "^pkg-config:([^:]+):(.+)$")
      string(APPEND ANOMDIFF_CONFIG_COMPONENTS
        "  _anomdiff_pkg_config(${CMAKE_MATCH_1} ${CMAKE_MATCH_2})\n")
    else()
      string(APPEND ANOMDIFF_CONFIG_COMPONENTS "  find_dependency(${_p})\n")
    endif()
  endforeach()
  string(APPEND ANOMDIFF_CONFIG_COMPONENTS "endmacro()\n")
endforeach()
set(ANOMDIFF_BUILT_COMPONENTS "${_modules}")

configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/anomdiffConfig.cmake.in
  ${PROJECT_BINARY_DIR}/anomdiffConfig.cmake INSTALL_DESTINATION ${_pkg_dir})
# 0.x: a minor release may change the interface, so only the same major.minor is compatible.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/anomdiffConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/anomdiffConfig.cmake
  ${PROJECT_BINARY_DIR}/anomdiffConfigVersion.cmake DESTINATION ${_pkg_dir} COMPONENT devel)

# pkg-config: anomdiff-NAME.pc per module (relocatable: paths relative to the .pc file), and
# anomdiff.pc requiring every one of them.
set(_pc_dir ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
file(RELATIVE_PATH ANOMDIFF_PC_PREFIX /${_pc_dir} /)
string(REGEX REPLACE "/$" "" ANOMDIFF_PC_PREFIX "\${pcfiledir}/${ANOMDIFF_PC_PREFIX}")
set(_all_requires "")
foreach(_m IN LISTS _modules)
  get_property(_uses GLOBAL PROPERTY ANOMDIFF_MODULE_USES_${_m})
  get_property(_requires GLOBAL PROPERTY ANOMDIFF_MODULE_PC_REQUIRES_${_m})
  get_property(_cflags GLOBAL PROPERTY ANOMDIFF_MODULE_PC_CFLAGS_${_m})
  get_property(_libs GLOBAL PROPERTY ANOMDIFF_MODULE_PC_LIBS_${_m})
  list(TRANSFORM _uses PREPEND "anomdiff-")
  list(PREPEND _requires ${_uses})
  list(JOIN _requires ", " ANOMDIFF_PC_REQUIRES)
  list(JOIN _cflags " " ANOMDIFF_PC_CFLAGS)
  list(JOIN _libs " " ANOMDIFF_PC_LIBS)
  set(ANOMDIFF_PC_NAME anomdiff-${_m})
  set(ANOMDIFF_PC_LIBRARY anomdiff_${_m})
  configure_file(${CMAKE_CURRENT_LIST_DIR}/anomdiff-module.pc.in
    ${PROJECT_BINARY_DIR}/pkgconfig/anomdiff-${_m}.pc @ONLY)
  install(FILES ${PROJECT_BINARY_DIR}/pkgconfig/anomdiff-${_m}.pc DESTINATION ${_pc_dir}
    COMPONENT devel)
  list(APPEND _all_requires anomdiff-${_m})
endforeach()
list(JOIN _all_requires ", " ANOMDIFF_PC_REQUIRES)
configure_file(${CMAKE_CURRENT_LIST_DIR}/anomdiff.pc.in ${PROJECT_BINARY_DIR}/pkgconfig/anomdiff.pc
  @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/pkgconfig/anomdiff.pc DESTINATION ${_pc_dir} COMPONENT devel)
