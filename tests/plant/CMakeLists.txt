cartpole_add_test(NAME analytic_plant_test SOURCES analytic_plant_test.cc
  LIBS cartpole::plant LABELS unit)
