add_library(cartpole_sim
  actuator.cc
  disturbances.cc
  sensors.cc
  simulator.cc
  tape.cc
)
add_library(cartpole::sim ALIAS cartpole_sim)
target_link_libraries(cartpole_sim
  PUBLIC cartpole::plant cartpole::controllers
  PRIVATE cartpole_warnings)
