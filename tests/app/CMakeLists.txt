# In-process tests of the audit text, plus end-to-end runs of the cartpole binary (exit codes and
# stderr), which needs the binary built first.
cartpole_add_test(NAME check_model_command_test SOURCES check_model_command_test.cc
  LIBS cartpole::commands LABELS unit)
target_compile_definitions(check_model_command_test PRIVATE
  CARTPOLE_BINARY="$<TARGET_FILE:cartpole>")
add_dependencies(check_model_command_test cartpole)
