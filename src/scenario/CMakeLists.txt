cartpole_add_library(scenario
  SOURCES controller_nominal.cc scenario.cc scenario_input_files.cc
  PUBLIC cartpole::sim cartpole::config yaml-cpp Eigen3::Eigen)
