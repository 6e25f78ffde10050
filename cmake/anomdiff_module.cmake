# anomdiff_module(NAME SOURCES a.cpp ... [DEPENDS targets...]
#                 [PACKAGES "find_dependency arguments" ...]
#                 [PC_REQUIRES pkg ...] [PC_CFLAGS flag ...] [PC_LIBS flag ...])
# defines the static library anomdiff_NAME, its alias anomdiff::NAME, and (with ANOMDIFF_INSTALL)
# its install rules: the library, its headers under include/anomdiff/NAME/ and the export set
# anomdiff-NAME-targets. PACKAGES are what the installed package must find again for this
# component (anomdiffConfig.cmake calls find_dependency with each, "pkg-config:PREFIX:MODULE"
# for a pkg-config IMPORTED_TARGET); the PC_ lists go into anomdiff-NAME.pc. The anomdiff::
# targets in DEPENDS are the component's own dependencies (cmake/anomdiff_package.cmake).
#
# Headers are included the same way in the tree and after installation, "NAME/file.hpp", from
# one include directory that holds nothing else of ours: build/include/anomdiff (a link per
# module to its source folder, plus the generated anomdiff_version.hpp) in the build tree,
# PREFIX/include/anomdiff once installed. The repository root is not on a consumer's path.
#
# What a module needs from outside is PUBLIC in DEPENDS (its headers or its static archive need
# it); the warning flags and the root include of anomdiff_build_flags stay PRIVATE.

set(ANOMDIFF_STAGED_INCLUDE_DIR ${PROJECT_BINARY_DIR}/include/anomdiff)
file(MAKE_DIRECTORY ${ANOMDIFF_STAGED_INCLUDE_DIR})
configure_file(${CMAKE_CURRENT_LIST_DIR}/anomdiff_version.hpp.in
  ${ANOMDIFF_STAGED_INCLUDE_DIR}/anomdiff_version.hpp @ONLY)
if(ANOMDIFF_INSTALL)
  install(FILES ${ANOMDIFF_STAGED_INCLUDE_DIR}/anomdiff_version.hpp
    DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/anomdiff COMPONENT devel)
endif()

function(anomdiff_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS;PACKAGES;PC_REQUIRES;PC_CFLAGS;PC_LIBS"
    ${ARGN})
  set(target anomdiff_${name})
  if(ARG_SOURCES)
    add_library(${target} ${ARG_SOURCES})
    set(scope PUBLIC)
    target_link_libraries(${target} PRIVATE $<BUILD_INTERFACE:anomdiff_build_flags>)
  else()  # a module that has no compiled sources yet
    add_library(${target} INTERFACE)
    set(scope INTERFACE)
  endif()
  target_link_libraries(${target} ${scope} ${ARG_DEPENDS})
  target_compile_features(${target} ${scope} cxx_std_20)
  target_include_directories(${target} ${scope}
    $<BUILD_INTERFACE:${ANOMDIFF_STAGED_INCLUDE_DIR}>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/anomdiff>)
  # Position-independent, so that a shared library (the Python module, a consumer's plugin)
  # can link the static archives.
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name} POSITION_INDEPENDENT_CODE ON)
  add_library(anomdiff::${name} ALIAS ${target})
  if(NOT EXISTS ${ANOMDIFF_STAGED_INCLUDE_DIR}/${name})
    file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR} ${ANOMDIFF_STAGED_INCLUDE_DIR}/${name} SYMBOLIC)
  endif()
  set_property(GLOBAL APPEND PROPERTY ANOMDIFF_MODULES ${name})
  set(uses "")
  foreach(dep IN LISTS ARG_DEPENDS)
    if(dep MATCHES "^anomdiff::(.+)$")
      list(APPEND uses ${CMAKE_MATCH_1})
    endif()
  endforeach()
  set_property(GLOBAL PROPERTY ANOMDIFF_MODULE_USES_${name} ${uses})
  set_property(GLOBAL PROPERTY ANOMDIFF_MODULE_PACKAGES_${name} ${ARG_PACKAGES})
  set_property(GLOBAL PROPERTY ANOMDIFF_MODULE_PC_REQUIRES_${name} ${ARG_PC_REQUIRES})
  set_property(GLOBAL PROPERTY ANOMDIFF_MODULE_PC_CFLAGS_${name} ${ARG_PC_CFLAGS})
  set_property(GLOBAL PROPERTY ANOMDIFF_MODULE_PC_LIBS_${name} ${ARG_PC_LIBS})

  if(ANOMDIFF_INSTALL)
    install(TARGETS ${target} EXPORT anomdiff-${name}-targets
      ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT devel
      LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT devel)
    install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/
      DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/anomdiff/${name} COMPONENT devel
      FILES_MATCHING PATTERN "*.hpp"
      PATTERN "detail" EXCLUDE)  # a module's internals (dem/detail: its JSON objects)
    install(EXPORT anomdiff-${name}-targets NAMESPACE anomdiff::
      DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/anomdiff COMPONENT devel)
  endif()
endfunction()
