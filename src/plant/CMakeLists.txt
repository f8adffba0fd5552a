add_library(cartpole_plant
  analytic_plant.cc
)
add_library(cartpole::plant ALIAS cartpole_plant)
target_link_libraries(cartpole_plant
  PUBLIC cartpole::model
  PRIVATE cartpole_warnings)
