cartpole_add_test(NAME sensors_test SOURCES sensors_test.cc LIBS cartpole::sim LABELS unit)
cartpole_add_test(NAME actuator_test SOURCES actuator_test.cc LIBS cartpole::sim LABELS unit)
cartpole_add_test(NAME disturbances_test SOURCES disturbances_test.cc LIBS cartpole::sim LABELS unit)
cartpole_add_test(NAME simulator_test SOURCES simulator_test.cc LIBS cartpole::sim LABELS unit)
