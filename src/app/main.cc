// The cartpole command-line tool. Each subcommand lives in its own *_command.cc and registers
// itself here; bad user input surfaces as cartpole::Error: "error: <message>", exit code 1.
#include <CLI/CLI.hpp>
#include <iostream>

#include "src/app/check_command.h"
#include "src/app/check_model_command.h"
#include "src/app/list_command.h"
#include "src/app/plot_command.h"
#include "src/app/render_command.h"
#include "src/app/run_command.h"
#include "cartpole/core/error.h"

int main(int argc, char** argv) {
  CLI::App app{"cartpole: physics-engine-in-the-loop cart-pole simulator"};
  app.require_subcommand(1);
  cartpole::add_check_command(app);
  cartpole::add_check_model_command(app);
  cartpole::add_list_command(app);
  cartpole::add_plot_command(app);
  cartpole::add_render_command(app);
  cartpole::add_run_command(app);
  try {
    CLI11_PARSE(app, argc, argv);  // parse errors keep CLI11's exit codes
  } catch (const cartpole::Error& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
