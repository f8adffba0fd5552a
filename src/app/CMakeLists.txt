# The subcommands, one *_command.cc each, in a library so tests can call them in-process.
add_library(cartpole_commands
  argument_checks.cc
  campaign_command.cc
  campaign_worker_command.cc
  check_command.cc
  check_model_command.cc
  commands.cc
  identify_command.cc
  interruption.cc
  list_command.cc
  margins_command.cc
  override_files.cc
  plot_command.cc
  render_command.cc
  report_command.cc
  run_command.cc
  run_state_options.cc
  shard_list.cc
  error_output.cc
  usage_errors.cc
)
add_library(cartpole::commands ALIAS cartpole_commands)
target_link_libraries(cartpole_commands
  PUBLIC cartpole::model cartpole::run cartpole::campaign cartpole::check cartpole::report cartpole::identify cartpole::margins
    CLI11::CLI11
  PRIVATE cartpole_warnings)
# Built without render/ or src/plot/, the commands that need them stop with a message
# (src/app/optional_modules.h); the definitions are 1 or 0.
target_compile_definitions(cartpole_commands PUBLIC
  CARTPOLE_WITH_RENDER=$<BOOL:${CARTPOLE_WITH_RENDER}> CARTPOLE_WITH_PLOTS=$<BOOL:${CARTPOLE_WITH_PLOTS}>)
if(CARTPOLE_WITH_RENDER)
  target_link_libraries(cartpole_commands PUBLIC cartpole::render)
endif()
if(CARTPOLE_WITH_PLOTS)
  target_link_libraries(cartpole_commands PUBLIC cartpole::plot)
endif()
target_include_directories(cartpole_commands PUBLIC ${PROJECT_SOURCE_DIR})

add_executable(cartpole main.cc)
target_link_libraries(cartpole PRIVATE cartpole::commands cartpole::plant cartpole_warnings)
# Controller type python (python/src/embedded_interpreter.h): scenarios naming a Python class.
target_compile_definitions(cartpole PRIVATE CARTPOLE_WITH_PYTHON=$<BOOL:${CARTPOLE_PYTHON_BUILT}>)
if(CARTPOLE_PYTHON_BUILT)
  target_link_libraries(cartpole PRIVATE cartpole_python_embed)
endif()
