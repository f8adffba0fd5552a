cartpole_add_test(NAME campaign_file_test SOURCES campaign_file_test.cc LIBS cartpole::campaign LABELS unit)
cartpole_add_test(NAME run_plan_test SOURCES run_plan_test.cc LIBS cartpole::campaign LABELS unit)
cartpole_add_test(NAME campaign_runner_test SOURCES campaign_runner_test.cc LIBS cartpole::campaign LABELS integration)
cartpole_add_test(NAME campaign_summary_test SOURCES campaign_summary_test.cc LIBS cartpole::campaign LABELS unit)
