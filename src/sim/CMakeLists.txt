cartpole_add_library(sim
  SOURCES actuator.cc disturbances.cc sensors.cc simulator.cc
  PUBLIC cartpole::plant cartpole::controllers)
