cartpole_add_test(NAME analytic_plant_test SOURCES analytic_plant_test.cc
  LIBS cartpole::plant LABELS unit)
cartpole_add_test(NAME bullet_plant_test SOURCES bullet_plant_test.cc test_models.cc
  LIBS cartpole::plant LABELS unit)
cartpole_add_test(NAME bullet_direct_step_test SOURCES bullet_direct_step_test.cc test_models.cc
  LIBS cartpole::plant PkgConfig::BULLET LABELS unit)
cartpole_add_test(NAME featherstone_layout_test SOURCES featherstone_layout_test.cc test_models.cc
  LIBS cartpole::plant LABELS unit)
cartpole_add_test(NAME plant_comparison_test SOURCES plant_comparison_test.cc test_models.cc
  LIBS cartpole::plant LABELS unit)
cartpole_add_test(NAME joint_dynamics_test SOURCES joint_dynamics_test.cc
  LIBS cartpole::plant LABELS unit)
