# cartpole_add_test(NAME <name> SOURCES <files...> [LIBS <targets...>] [LABELS <labels...>])
# One GoogleTest executable whose tests are registered with ctest, run from the repository top
# so tests can name files like models/cartpole.urdf and tests/data/... relative to it.
# The label `threads` marks code that runs on more than one thread (the tsan preset runs
# `ctest -L threads`); such a test is also a dependency of the target threads_tests, which builds
# only what that run needs.
add_custom_target(threads_tests)
function(cartpole_add_test)
  cmake_parse_arguments(ARG "" "NAME" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${ARG_NAME} ${ARG_SOURCES})
  target_link_libraries(${ARG_NAME} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gmock GTest::gtest_main
    cartpole_warnings)
  target_include_directories(${ARG_NAME} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${ARG_NAME} PRIVATE CARTPOLE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # gtest_discover_tests (CMake 3.25) writes LABELS "a;b" as LABELS a b, which keeps only a: it
  # gets the first label, and a file ctest includes after the discovered tests (listed in
  # <name>_TESTS) sets them all.
  set(first_label "")
  if(ARG_LABELS)
    list(GET ARG_LABELS 0 first_label)
  endif()
  gtest_discover_tests(${ARG_NAME}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    PROPERTIES LABELS "${first_label}"
    DISCOVERY_TIMEOUT 60)
  list(LENGTH ARG_LABELS label_count)
  if(label_count GREATER 1)
    set(labels_file ${CMAKE_CURRENT_BINARY_DIR}/${ARG_NAME}_labels.cmake)
    file(WRITE ${labels_file} "if(${ARG_NAME}_TESTS)\n"
      "  set_tests_properties(\${${ARG_NAME}_TESTS} PROPERTIES LABELS \"${ARG_LABELS}\")\nendif()\n")
    set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${labels_file})
  endif()
  if("threads" IN_LIST ARG_LABELS)
    add_dependencies(threads_tests ${ARG_NAME})
  endif()
endfunction()
