cartpole_add_test(NAME core_test SOURCES demand_test.cc error_test.cc name_lists_test.cc parameters_test.cc pass_fail_scan_test.cc shell_words_test.cc utf8_test.cc video_settings_test.cc LIBS cartpole::core LABELS unit)
# Errors of the readers above core (scenario, campaign, URDF) carry their location as data.
cartpole_add_test(NAME located_errors_test SOURCES located_errors_test.cc
  LIBS cartpole::scenario cartpole::campaign cartpole::model LABELS unit)
