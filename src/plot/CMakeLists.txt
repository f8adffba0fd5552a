# The figures of a run, rendered by PLplot (pngcairo and svg drivers). Through pkg-config:
# Debian's plplotConfig.cmake imports every binding (Tcl, Qt, ...) and fails unless all of them
# are installed.
pkg_check_modules(PLPLOT REQUIRED IMPORTED_TARGET plplot-c++)
add_library(cartpole_plot figure.cc run_plots.cc)
add_library(cartpole::plot ALIAS cartpole_plot)
target_link_libraries(cartpole_plot
  PUBLIC cartpole::scenario cartpole::sim
  PRIVATE cartpole::io PkgConfig::PLPLOT cartpole_warnings)
