add_library(cartpole_plant
  analytic_plant.cc
  bullet_plant.cc
  featherstone_layout.cc
  plant_comparison.cc
)
add_library(cartpole::plant ALIAS cartpole_plant)
target_link_libraries(cartpole_plant
  PUBLIC cartpole::model
  PRIVATE cartpole_warnings PkgConfig::BULLET)
