# The subcommands, one *_command.cc each, in a library so tests can call them in-process.
add_library(cartpole_commands
  check_command.cc
  check_model_command.cc
  plot_command.cc
  render_command.cc
  run_command.cc
)
add_library(cartpole::commands ALIAS cartpole_commands)
target_link_libraries(cartpole_commands
  PUBLIC cartpole::model cartpole::run cartpole::check cartpole::plot cartpole::render CLI11::CLI11
  PRIVATE cartpole_warnings)

add_executable(cartpole main.cc)
target_link_libraries(cartpole PRIVATE cartpole::commands cartpole::plant cartpole_warnings)
