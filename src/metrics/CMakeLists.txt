cartpole_add_library(metrics SOURCES balance_metrics.cc PUBLIC cartpole::core)
