cartpole_add_library(metrics SOURCES balance_metrics.cc builtin_metrics.cc PUBLIC cartpole::core)
