# Checks the controller boundary (controllers/CMakeLists.txt): every #include in the C++ files
# under SCAN_DIR must be one of
#   <Eigen/...>, <unsupported/Eigen/...>, a C++ standard library header,
#   "cartpole/controllers/...", the headers listed in allowed_quoted and allowed_system_headers below.
# Anything else (a plant or Bullet header, a macro include) is reported as file:line and fails.
# Usage: cmake -DSCAN_DIR=<dir> -P check_include_boundary.cmake
cmake_minimum_required(VERSION 3.25)
if(DEFINED SCAN_DIR)
  get_filename_component(SCAN_DIR "${SCAN_DIR}" ABSOLUTE)
endif()
if(NOT DEFINED SCAN_DIR OR NOT IS_DIRECTORY "${SCAN_DIR}")
  message(FATAL_ERROR "check_include_boundary: SCAN_DIR must name a directory (got '${SCAN_DIR}')")
endif()

include(${CMAKE_CURRENT_LIST_DIR}/../support/standard_headers.cmake)
set(allowed_quoted "cartpole/core/signals.h" "cartpole/core/error.h" "src/core/demand.h"
  "src/core/number_format.h"
  "cartpole/core/name_lists.h" "cartpole/core/parameters.h" "cartpole/core/registry.h"
  # The plugin ABI: a pure C header with no dependencies (controllers/plugin/).
  "cartpole/controller_plugin.h")
# System headers beyond the standard library. dlfcn.h: controllers/plugin/ loads controller plugins
# with dlopen/dlsym; it gives access to no part of the simulator.
# unistd.h: controllers/plugin/plugin_output.cc points fd 1 at stderr while plugin code runs (dup2).
set(allowed_system_headers dlfcn.h unistd.h)

file(GLOB_RECURSE sources RELATIVE "${SCAN_DIR}" "${SCAN_DIR}/*.h" "${SCAN_DIR}/*.hh" "${SCAN_DIR}/*.hpp"
     "${SCAN_DIR}/*.cc" "${SCAN_DIR}/*.cpp" "${SCAN_DIR}/*.cxx" "${SCAN_DIR}/*.inc")
list(SORT sources)
set(violations 0)
set(scanned 0)
foreach(source IN LISTS sources)
  math(EXPR scanned "${scanned} + 1")
  file(STRINGS "${SCAN_DIR}/${source}" lines)
  set(line_number 0)
  foreach(line IN LISTS lines)
    math(EXPR line_number "${line_number} + 1")
    if(NOT line MATCHES "^[ \t]*#[ \t]*include")
      continue()
    endif()
    set(allowed FALSE)
    if(line MATCHES "^[ \t]*#[ \t]*include[ \t]*<([^>]+)>")
      set(header "${CMAKE_MATCH_1}")
      set(shown "<${header}>")
      if(header MATCHES "^(unsupported/)?Eigen/[A-Za-z0-9_]+$")
        set(allowed TRUE)
      elseif(header IN_LIST standard_headers OR header IN_LIST allowed_system_headers)
        set(allowed TRUE)
      endif()
    elseif(line MATCHES "^[ \t]*#[ \t]*include[ \t]*\"([^\"]+)\"")
      set(header "${CMAKE_MATCH_1}")
      set(shown "\"${header}\"")
      if(header MATCHES "^(cartpole/)?controllers/[A-Za-z0-9_/]+\\.h$" AND NOT header MATCHES "\\.\\.")
        set(allowed TRUE)
      elseif(header IN_LIST allowed_quoted)
        set(allowed TRUE)
      endif()
    else()
      string(STRIP "${line}" shown)
    endif()
    if(NOT allowed)
      math(EXPR violations "${violations} + 1")
      message(STATUS "${source}:${line_number}: forbidden #include ${shown}")
    endif()
  endforeach()
endforeach()

if(scanned EQUAL 0)
  message(FATAL_ERROR "check_include_boundary: no C++ files under ${SCAN_DIR}")
endif()
if(violations GREATER 0)
  message(FATAL_ERROR "check_include_boundary: ${violations} forbidden #include line(s) in ${SCAN_DIR}; "
    "the controllers library may include only Eigen, the standard library, cartpole/controllers/... and "
    "${allowed_quoted} ${allowed_system_headers} (see controllers/CMakeLists.txt)")
endif()
message(STATUS "check_include_boundary: ${scanned} files under ${SCAN_DIR}, all includes allowed")
