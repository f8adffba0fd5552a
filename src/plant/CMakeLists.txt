cartpole_add_library(plant
  SOURCES analytic_engine.cc analytic_plant.cc builtin_engines.cc bullet_direct_step.cc bullet_engine.cc
          bullet_engine_settings.cc bullet_plant.cc featherstone_layout.cc joint_dynamics.cc plant.cc plant_comparison.cc
  PUBLIC cartpole::model
  PRIVATE PkgConfig::BULLET)
