# The report pages (include/cartpole/report/): DIR/report.html of a campaign and RUN_DIR/report.html
# of a run, self-contained HTML with inline CSS and SVG charts written here (no third-party JS).
# Plots and videos come from src/plot/ and render/ when the build has them.
cartpole_add_library(report
  SOURCES html.cc charts.cc media.cc run_report.cc campaign_report.cc
  PUBLIC cartpole::campaign cartpole::run cartpole::check
  PRIVATE cartpole::io yaml-cpp)
target_compile_definitions(cartpole_report PRIVATE
  CARTPOLE_WITH_RENDER=$<BOOL:${CARTPOLE_WITH_RENDER}> CARTPOLE_WITH_PLOTS=$<BOOL:${CARTPOLE_WITH_PLOTS}>)
if(CARTPOLE_WITH_PLOTS)
  target_link_libraries(cartpole_report PRIVATE cartpole::plot)
endif()
if(CARTPOLE_WITH_RENDER)
  target_link_libraries(cartpole_report PRIVATE cartpole::render)
endif()
