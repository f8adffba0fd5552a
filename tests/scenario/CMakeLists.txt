cartpole_add_test(NAME scenario_test SOURCES scenario_test.cc
  LIBS cartpole::scenario LABELS unit)
cartpole_add_test(NAME bad_scenarios_test SOURCES bad_scenarios_test.cc LABELS integration)
target_compile_definitions(bad_scenarios_test PRIVATE CARTPOLE_BINARY="$<TARGET_FILE:cartpole>")
add_dependencies(bad_scenarios_test cartpole)
cartpole_add_test(NAME controller_nominal_test SOURCES controller_nominal_test.cc
  LIBS cartpole::scenario cartpole::plant LABELS unit)
cartpole_add_test(NAME model_nominal_scenario_test SOURCES model_nominal_scenario_test.cc
  LIBS cartpole::scenario LABELS unit)
cartpole_add_test(NAME scenario_input_files_test SOURCES scenario_input_files_test.cc
  LIBS cartpole::scenario LABELS unit)
cartpole_add_test(NAME compiled_scenario_test SOURCES compiled_scenario_test.cc
  LIBS cartpole::run LABELS unit threads)
