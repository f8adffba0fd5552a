# The figures of a run, rendered by PLplot (pngcairo and svg drivers). Through pkg-config:
# Debian's plplotConfig.cmake imports every binding (Tcl, Qt, ...) and fails unless all of them
# are installed.
pkg_check_modules(PLPLOT REQUIRED IMPORTED_TARGET plplot-c++)
cartpole_add_library(plot
  SOURCES figure.cc run_plots.cc
  PUBLIC cartpole::core
  PRIVATE PkgConfig::PLPLOT)
