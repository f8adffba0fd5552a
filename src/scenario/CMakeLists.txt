add_library(cartpole_scenario
  controller_factory.cc
  did_you_mean.cc
  scenario.cc
  yaml_reader.cc
)
add_library(cartpole::scenario ALIAS cartpole_scenario)
target_link_libraries(cartpole_scenario
  PUBLIC cartpole::sim yaml-cpp Eigen3::Eigen
  PRIVATE cartpole_warnings)
