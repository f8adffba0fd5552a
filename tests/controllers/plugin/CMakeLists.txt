# The plugin controller: the example C plugin (examples/plugin_controller/, compiled here from its
# source without its own CMake project) and one bad plugin per failure mode (tests/data/plugins/),
# all C99 MODULE libraries like a user's, loaded by the test through scenarios.
enable_language(C)

set(plugin_output_dir ${CMAKE_CURRENT_BINARY_DIR}/plugins)
# cartpole_warnings carries C++-only flags; the C plugins get the same checks spelled for C.
set(plugin_c_warnings -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wstrict-prototypes)
if(CARTPOLE_WARNINGS_AS_ERRORS)
  list(APPEND plugin_c_warnings -Werror)
endif()

# cartpole_test_plugin(<name> <source>): lib<name>.so in ${plugin_output_dir}.
function(cartpole_test_plugin name source)
  set(target cartpole_test_plugin_${name})
  add_library(${target} MODULE ${source})
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/include)
  target_compile_options(${target} PRIVATE ${plugin_c_warnings})
  set_target_properties(${target} PROPERTIES OUTPUT_NAME ${name}
    LIBRARY_OUTPUT_DIRECTORY ${plugin_output_dir}
    C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF C_VISIBILITY_PRESET hidden)
  set_property(DIRECTORY APPEND PROPERTY cartpole_test_plugins ${target})
endfunction()

cartpole_test_plugin(linear_feedback_plugin ${PROJECT_SOURCE_DIR}/examples/plugin_controller/linear_feedback_plugin.c)
foreach(defect missing_update_symbol abi_version_mismatch create_fails reset_reports_error
               update_reports_error returns_nan_force bad_channel_name abi_version_1
               state_entry_points_incomplete prints_to_stdout
               crashes_when_told)
  cartpole_test_plugin(${defect} ${PROJECT_SOURCE_DIR}/tests/data/plugins/${defect}.c)
endforeach()

cartpole_add_test(NAME plugin_controller_test SOURCES plugin_controller_test.cc
  LIBS cartpole::run LABELS integration)
target_compile_definitions(plugin_controller_test PRIVATE
  CARTPOLE_TEST_PLUGIN_DIR="${plugin_output_dir}" CARTPOLE_BINARY="$<TARGET_FILE:cartpole>")
get_property(test_plugins DIRECTORY PROPERTY cartpole_test_plugins)
add_dependencies(plugin_controller_test ${test_plugins} cartpole)
