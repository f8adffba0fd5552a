cartpole_add_test(NAME scenario_run_test SOURCES scenario_run_test.cc LIBS cartpole::run LABELS integration)
