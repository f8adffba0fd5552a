# The installable package: `cmake --install` puts the libraries, their public headers, the
# `cartpole` command, the models and the scenarios under a prefix, with a cartpoleConfig.cmake
# so that another project can `find_package(cartpole)` and link cartpole::<name>.
#   <prefix>/bin/cartpole
#   <prefix>/include/cartpole/<module>/*.h
#   <prefix>/lib/libcartpole_<name>.a
#   <prefix>/lib/cmake/cartpole/cartpole{Config,ConfigVersion,Targets}.cmake
#   <prefix>/share/cartpole/{models,scenarios}/
# tests/package/ installs a build tree into a temporary prefix and builds examples/custom_controller
# against it.
include(CMakePackageConfigHelpers)

set(CARTPOLE_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/cartpole)
set(CARTPOLE_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/cartpole)

get_property(cartpole_exported_targets GLOBAL PROPERTY CARTPOLE_EXPORTED_TARGETS)
# The public headers are C++20, so a consumer compiles them as C++20 at least.
foreach(target IN LISTS cartpole_exported_targets)
  target_compile_features(${target} INTERFACE cxx_std_20)
endforeach()
install(TARGETS ${cartpole_exported_targets} EXPORT cartpoleTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# Headers of the optional modules go only with their libraries.
set(cartpole_header_excludes)
if(NOT CARTPOLE_WITH_RENDER)
  list(APPEND cartpole_header_excludes PATTERN render EXCLUDE)
endif()
if(NOT CARTPOLE_WITH_PLOTS)
  list(APPEND cartpole_header_excludes PATTERN plot EXCLUDE)
endif()
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/cartpole DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
  FILES_MATCHING PATTERN "*.h" ${cartpole_header_excludes})

install(EXPORT cartpoleTargets NAMESPACE cartpole:: DESTINATION ${CARTPOLE_INSTALL_CMAKEDIR})

configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/cartpoleConfig.cmake.in
  ${PROJECT_BINARY_DIR}/cmake/cartpoleConfig.cmake
  INSTALL_DESTINATION ${CARTPOLE_INSTALL_CMAKEDIR}
  PATH_VARS CARTPOLE_INSTALL_DATADIR)
# 0.x: a new minor version may change the API, so only the same minor version is compatible.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/cmake/cartpoleConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/cmake/cartpoleConfig.cmake ${PROJECT_BINARY_DIR}/cmake/cartpoleConfigVersion.cmake
  DESTINATION ${CARTPOLE_INSTALL_CMAKEDIR})

# The command line, and the data its README commands and the shipped scenarios name. The scenarios
# reach their model as ../models/<file>, which holds in the installed layout too.
install(TARGETS cartpole RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/models ${PROJECT_SOURCE_DIR}/scenarios DESTINATION ${CARTPOLE_INSTALL_DATADIR})
