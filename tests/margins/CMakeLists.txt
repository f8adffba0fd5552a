# The margins library: the linear loop's margins against hand-worked cases, the boundary search
# against known boundaries, and short runs on the engines.
cartpole_add_test(NAME loop_margins_test SOURCES loop_margins_test.cc LIBS cartpole::margins LABELS unit)
