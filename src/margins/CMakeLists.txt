# Robustness margins (include/cartpole/margins/): the linear loop's predicted margins, the
# boundary searches on the engine, the region of attraction, and their summary and report page.
find_package(Threads REQUIRED)
cartpole_add_library(margins
  SOURCES loop_margins.cc predicted_margins.cc boundary_search.cc margin_runs.cc standard_margins.cc
          margin_study.cc lyapunov_region.cc region_of_attraction.cc margins_summary.cc margins_report.cc
  PUBLIC cartpole::run cartpole::controllers nlohmann_json::nlohmann_json
  PRIVATE cartpole::report Threads::Threads)
