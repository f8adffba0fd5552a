cartpole_add_library(run
  SOURCES run_directory.cc scenario_run.cc
  PUBLIC cartpole::scenario cartpole::metrics cartpole::io cartpole::plant cartpole::model)
