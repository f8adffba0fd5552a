# The margins library: the linear loop's margins against hand-worked cases, the boundary search
# against known boundaries, and short runs on the engines.
cartpole_add_test(NAME loop_margins_test SOURCES loop_margins_test.cc LIBS cartpole::margins LABELS unit)
cartpole_add_test(NAME boundary_search_test SOURCES boundary_search_test.cc LIBS cartpole::margins LABELS unit)
cartpole_add_test(NAME predicted_margins_test SOURCES predicted_margins_test.cc LIBS cartpole::margins LABELS unit)
cartpole_add_test(NAME lyapunov_region_test SOURCES lyapunov_region_test.cc LIBS cartpole::margins LABELS unit)
# Runs on two threads (the searches and their rounds).
cartpole_add_test(NAME margin_study_test SOURCES margin_study_test.cc LIBS cartpole::margins LABELS unit threads)
cartpole_add_test(NAME region_of_attraction_test SOURCES region_of_attraction_test.cc LIBS cartpole::margins
  LABELS unit threads)
cartpole_add_test(NAME standard_margins_test SOURCES standard_margins_test.cc LIBS cartpole::margins LABELS unit)
cartpole_add_test(NAME margin_runs_test SOURCES margin_runs_test.cc LIBS cartpole::margins LABELS unit threads)
cartpole_add_test(NAME margins_summary_test SOURCES margins_summary_test.cc LIBS cartpole::margins LABELS unit)
cartpole_add_test(NAME margins_report_test SOURCES margins_report_test.cc LIBS cartpole::margins cartpole::report
  LABELS unit)
