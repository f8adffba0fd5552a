// The cartpole command-line tool. Each subcommand lives in its own *_command.cc and registers
// itself here; bad user input (a usage error, or a cartpole::Error: "error: <message>") exits 1.
#include <CLI/CLI.hpp>
#include <iostream>

#include "src/app/campaign_command.h"
#include "src/app/check_command.h"
#include "src/app/check_model_command.h"
#include "src/app/list_command.h"
#include "src/app/plot_command.h"
#include "src/app/render_command.h"
#include "src/app/report_command.h"
#include "src/app/run_command.h"
#include "cartpole/core/error.h"

int main(int argc, char** argv) {
  CLI::App app{"cartpole: physics-engine-in-the-loop cart-pole simulator"};
  app.require_subcommand(1);
  cartpole::add_campaign_command(app);
  cartpole::add_check_command(app);
  cartpole::add_check_model_command(app);
  cartpole::add_list_command(app);
  cartpole::add_plot_command(app);
  cartpole::add_render_command(app);
  cartpole::add_report_command(app);  // after campaign: adds `campaign report` and --no-report
  cartpole::add_run_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::RuntimeError& e) {
    return e.get_exit_code();  // a subcommand's verdict: 2 golden check failed, 3 run ended early
  } catch (const CLI::Success& e) {
    return app.exit(e);  // --help: prints it, exit 0
  } catch (const CLI::ParseError& e) {
    // A usage error is bad input like any other: CLI11's message, and exit 1 (README, exit codes).
    app.exit(e);
    return 1;
  } catch (const cartpole::Error& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
