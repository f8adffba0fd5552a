add_executable(cartpole main.cc)
target_link_libraries(cartpole PRIVATE cartpole::plant cartpole::model CLI11::CLI11 cartpole_warnings)
