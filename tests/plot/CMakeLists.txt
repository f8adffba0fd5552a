find_package(PNG REQUIRED)
cartpole_add_test(NAME figure_test SOURCES figure_test.cc LIBS cartpole::plot PNG::PNG LABELS plot)
cartpole_add_test(NAME run_plots_test SOURCES run_plots_test.cc LIBS cartpole::plot cartpole::scenario PNG::PNG LABELS plot)
