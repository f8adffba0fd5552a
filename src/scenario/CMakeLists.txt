cartpole_add_library(scenario
  SOURCES scenario.cc yaml_reader.cc
  PUBLIC cartpole::sim yaml-cpp Eigen3::Eigen)
