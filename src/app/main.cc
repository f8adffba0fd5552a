// The cartpole command-line tool. Each subcommand lives in its own *_command.cc and registers
// itself here; bad user input (a usage error, or a cartpole::Error: "error: <message>") exits 1;
// SIGINT or SIGTERM at any phase exits 3 (src/app/interruption.h).
#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>
#include <new>

#include "src/app/campaign_command.h"
#include "src/app/check_command.h"
#include "src/app/check_model_command.h"
#include "src/app/interruption.h"
#include "src/app/list_command.h"
#include "src/app/plot_command.h"
#include "src/app/render_command.h"
#include "src/app/report_command.h"
#include "src/app/run_command.h"
#include "cartpole/core/error.h"
#include "cartpole/core/interrupted.h"

int main(int argc, char** argv) {
  const cartpole::InterruptionGuard interruption;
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
  } catch (const cartpole::Interrupted& e) {
    std::cerr << "interrupted (" << cartpole::interrupting_signal_name() << "): " << e.what() << "\n";
    return 3;
  } catch (const cartpole::Error& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  } catch (const std::bad_alloc&) {
    std::cerr << "error: out of memory\n";
    return 1;
  } catch (const std::exception& e) {
    // Not bad input but a defect of this tool: said as such, never an abort.
    std::cerr << "internal error (please report it with the command line): " << e.what() << "\n";
    return 1;
  }
  if (cartpole::interrupted()) {
    // The signal came during a phase that finishes what it does (loading, writing, plotting).
    std::cerr << "interrupted (" << cartpole::interrupting_signal_name()
              << "): the command had finished its work, and its outputs are complete\n";
    return 3;
  }
  return 0;
}
