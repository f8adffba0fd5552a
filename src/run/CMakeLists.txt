cartpole_add_library(run
  SOURCES run_directory.cc run_state_file.cc saved_run.cc scenario_run.cc
  PUBLIC cartpole::scenario cartpole::metrics cartpole::io cartpole::plant cartpole::model)
