cartpole_add_test(NAME core_test SOURCES did_you_mean_test.cc demand_test.cc shell_words_test.cc utf8_test.cc video_settings_test.cc LIBS cartpole::core LABELS unit)
