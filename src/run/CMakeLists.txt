add_library(cartpole_run scenario_run.cc)
add_library(cartpole::run ALIAS cartpole_run)
target_link_libraries(cartpole_run
  PUBLIC cartpole::scenario cartpole::metrics cartpole::io cartpole::plant cartpole::model
  PRIVATE cartpole_warnings)
