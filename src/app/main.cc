// The cartpole command-line tool. Each subcommand lives in its own *_command.cc and registers
// itself here; bad user input (a usage error, or a cartpole::Error: "error: <message>", or one
// JSON object a line with --error-format json, src/app/error_output.h) exits 1;
// SIGINT or SIGTERM at any phase exits 3 (src/app/interruption.h).
#include <CLI/CLI.hpp>
#include <algorithm>
#include <exception>
#include <filesystem>
#include <iostream>
#include <new>
#include <string>
#include <vector>

#include "src/app/campaign_worker_command.h"
#include "src/app/commands.h"
#include "src/app/error_output.h"
#include "src/app/interruption.h"
#include "src/app/usage_errors.h"
#include "cartpole/core/name_lists.h"
#include "cartpole/core/error.h"
#include "src/core/interrupted.h"
#if CARTPOLE_WITH_PYTHON
#include "python/src/embedded_interpreter.h"
#endif

int main(int argc, char** argv) {
  const cartpole::InterruptionGuard interruption;
#if CARTPOLE_WITH_PYTHON
  cartpole::register_embedded_python_controllers();
#endif
  // A campaign's worker process (--isolation process), before any command-line parsing.
  if (argc > 1 && std::string(argv[1]) == cartpole::kCampaignWorkerCommand) {
    return cartpole::run_campaign_worker_command(argc, argv);
  }
  CLI::App app{"cartpole: physics-engine-in-the-loop cart-pole simulator"};
  cartpole::add_all_commands(app);
  const cartpole::ErrorFormat error_format = cartpole::error_format_in(argc, argv);
  const auto report = [error_format](const cartpole::Error& e) { cartpole::print_error(std::cerr, error_format, e); };
  try {
    if (argc > 1 && argv[1][0] != '-') {
      // CLI11 would only say that a subcommand is required: name the word and the commands.
      std::vector<std::string> commands;
      for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
        commands.push_back(sub->get_name());
      }
      if (std::find(commands.begin(), commands.end(), argv[1]) == commands.end()) {
        throw cartpole::Error(std::string("unknown command '") + argv[1] + "'" +
                              cartpole::did_you_mean(argv[1], commands) + "; the commands are " +
                              cartpole::join(commands) + " (cartpole --help)");
      }
    }
    app.parse(argc, argv);
  } catch (const CLI::RuntimeError& e) {
    return e.get_exit_code();  // a subcommand's verdict: 2 golden check failed, 3 run ended early
  } catch (const CLI::Success& e) {
    return app.exit(e);  // --help: prints it, exit 0
  } catch (const CLI::ParseError& e) {
    // A usage error is bad input like any other: said in the tool's words, exit 1 (README, exit codes).
    report(cartpole::usage_error(app, e));
    return 1;
  } catch (const cartpole::Interrupted& e) {
    std::cerr << "interrupted (" << cartpole::interrupting_signal_name() << "): " << e.what() << "\n";
    return 3;
  } catch (const cartpole::Error& e) {
    report(e);
    return 1;
  } catch (const std::filesystem::filesystem_error& e) {
    // A path the file system refuses (too long, a component that is a file): the path and why.
    report(cartpole::Error(cartpole::SourceLocation{e.path1().empty() ? std::string("''") : e.path1().string(), 0, 0, "", ""},
                           e.code().message()));
    return 1;
  } catch (const std::bad_alloc&) {
    report(cartpole::Error("out of memory"));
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
