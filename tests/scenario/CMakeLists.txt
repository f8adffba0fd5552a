cartpole_add_test(NAME scenario_test SOURCES scenario_test.cc
  LIBS cartpole::scenario LABELS unit)
cartpole_add_test(NAME bad_scenarios_test SOURCES bad_scenarios_test.cc LABELS integration)
target_compile_definitions(bad_scenarios_test PRIVATE CARTPOLE_BINARY="$<TARGET_FILE:cartpole>")
add_dependencies(bad_scenarios_test cartpole)
