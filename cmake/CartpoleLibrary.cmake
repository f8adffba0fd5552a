# cartpole_add_library(<name> [INTERFACE] SOURCES <files...> [PUBLIC <deps...>] [PRIVATE <deps...>])
# One library of the package: target cartpole_<name>, alias and exported name cartpole::<name>.
# Public headers live under include/cartpole/<module>/ (the package's include root); headers that
# only the sources need stay beside them and are reached from the repository top ("src/model/...").
# Every library is recorded in the global property CARTPOLE_EXPORTED_TARGETS for install(EXPORT).
function(cartpole_add_library name)
  cmake_parse_arguments(ARG "INTERFACE" "" "SOURCES;PUBLIC;PRIVATE" ${ARGN})
  set(target cartpole_${name})
  if(ARG_INTERFACE)
    add_library(${target} INTERFACE)
    target_include_directories(${target} INTERFACE
      $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
    target_link_libraries(${target} INTERFACE ${ARG_PUBLIC})
  else()
    add_library(${target} ${ARG_SOURCES})
    target_include_directories(${target}
      PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
      PRIVATE ${PROJECT_SOURCE_DIR})
    target_link_libraries(${target} PUBLIC ${ARG_PUBLIC} PRIVATE ${ARG_PRIVATE} $<BUILD_INTERFACE:cartpole_warnings>)
    set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  endif()
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name})
  add_library(cartpole::${name} ALIAS ${target})
  set_property(GLOBAL APPEND PROPERTY CARTPOLE_EXPORTED_TARGETS ${target})
endfunction()
