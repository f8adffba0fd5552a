cartpole_add_library(scenario
  SOURCES scenario.cc
  PUBLIC cartpole::sim cartpole::config yaml-cpp Eigen3::Eigen)
