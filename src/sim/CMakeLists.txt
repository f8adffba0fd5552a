cartpole_add_library(sim
  SOURCES actuator.cc builtin_disturbances.cc disturbances.cc run_loop.cc sensors.cc simulator.cc
          disturbance_kinds/cart_force.cc disturbance_kinds/force_at_point.cc disturbance_kinds/impulse.cc
          disturbance_kinds/paper_phi.cc disturbance_kinds/pole_torque.cc
  PUBLIC cartpole::plant cartpole::controllers cartpole::config)
