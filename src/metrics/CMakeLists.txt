add_library(cartpole_metrics balance_metrics.cc)
add_library(cartpole::metrics ALIAS cartpole_metrics)
target_link_libraries(cartpole_metrics PUBLIC cartpole::sim PRIVATE cartpole_warnings)
