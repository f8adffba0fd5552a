cartpole_add_test(NAME cart_pole_geometry_test SOURCES cart_pole_geometry_test.cc
  LIBS cartpole::model LABELS unit)
