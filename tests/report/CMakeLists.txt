# The report pages: unit tests of the HTML writer and the chart computations, and the pages in a
# headless Chromium (label `report`; /usr/bin/chromium, from scripts/setup.sh, must be there: the
# test fails, it does not skip, without it).
cartpole_add_test(NAME report_html_test SOURCES report_html_test.cc LIBS cartpole::report LABELS unit)

find_package(PNG REQUIRED)
cartpole_add_test(NAME report_browser_test SOURCES report_browser_test.cc
  LIBS PNG::PNG nlohmann_json::nlohmann_json LABELS report)
target_compile_definitions(report_browser_test PRIVATE
  CARTPOLE_BINARY="$<TARGET_FILE:cartpole>" CARTPOLE_WITH_RENDER=$<BOOL:${CARTPOLE_WITH_RENDER}>
  CARTPOLE_WITH_PLOTS=$<BOOL:${CARTPOLE_WITH_PLOTS}>)
add_dependencies(report_browser_test cartpole)
