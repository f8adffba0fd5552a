cartpole_add_library(plant
  SOURCES analytic_plant.cc bullet_plant.cc featherstone_layout.cc plant_comparison.cc
  PUBLIC cartpole::model
  PRIVATE PkgConfig::BULLET)
