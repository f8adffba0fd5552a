cartpole_add_test(NAME balance_metrics_test SOURCES balance_metrics_test.cc LIBS cartpole::metrics LABELS unit)
