#include "src/app/identify_command.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>

#include "cartpole/core/error.h"
#include "src/app/argument_checks.h"
#include "src/app/interruption.h"
#include "src/identify/identification.h"
#include "src/identify/identification_outputs.h"

namespace cartpole {

void add_identify_command(CLI::App& app) {
  struct Arguments {
    identify::IdentifyOptions options;
    std::string out;
  };
  auto arguments = std::make_shared<Arguments>();
  identify::IdentifyOptions& o = arguments->options;
  CLI::App* command = app.add_subcommand(
      "identify", "Fit the model's masses, damping and friction to recorded experiments (docs/identification.md)");
  command->add_option("--model", o.model_path, "URDF of the rig (the starting point and the fixed values)")
      ->required()
      ->check(non_empty_path());
  command->add_option("--log", o.logs, "A CSV log or a cartpole run directory (repeatable)")->required()->check(non_empty_path());
  command->add_option("--fit", o.fit, "A parameter to fit (repeatable; default: cart.mass pole.com pole.inertia, dampings, frictions)");
  command->add_option("--fix", o.fix, "KEY=VALUE: hold a parameter at a known value (repeatable), e.g. pole.mass=0.118");
  command->add_option("--out", arguments->out, "Output directory (identified.yaml, fit.json, report.html)")->required()->check(non_empty_path());
  command->add_option("--segment", o.segment_seconds, "Multiple-shooting segment length [s] (default 0.25)");
  CLI::Option* max_delay =
      command->add_option("--max-delay-steps", o.max_delay_steps, "Largest input delay searched, physics steps (default 10)")
          ->check(whole_number_in(0, 1000));
  command->add_option("--gravity", o.gravity, "Gravity [m/s²] for CSV logs (default 9.8; a run directory has its own)");
  command->add_option("--horizon", o.replay_horizon, "Bullet replay horizon [s] (default 1)");
  command->callback([arguments, max_delay] {
    identify::IdentifyOptions& options = arguments->options;
    options.should_stop = [] { return interrupted(); };
    if (max_delay->count() > 0 && std::find(options.fit.begin(), options.fit.end(), identify::kDelayKey) == options.fit.end()) {
      throw Error("--max-delay-steps: only with --fit input.delay (the range of the delay search)");
    }
    if (!(std::isfinite(options.segment_seconds) && options.segment_seconds > 0.0)) {
      throw Error("--segment: expected a duration > 0 s, got " + std::to_string(options.segment_seconds));
    }
    if (!(std::isfinite(options.gravity) && options.gravity > 0.0)) {
      throw Error("--gravity: expected a number > 0 m/s², got " + std::to_string(options.gravity));
    }
    if (!(std::isfinite(options.replay_horizon) && options.replay_horizon > 0.0)) {
      throw Error("--horizon: expected a duration > 0 s, got " + std::to_string(options.replay_horizon));
    }
    if (std::filesystem::exists(arguments->out) && !std::filesystem::is_directory(arguments->out)) {
      throw Error(arguments->out + ": cannot create the output directory: it is a file");
    }
    const identify::IdentificationResult result = identify::identify(options);
    // Written only after the fit: bad input leaves no directory behind.
    identify::write_identification(result, arguments->out);
    identify::print_summary(result, std::cout);
    std::cout << "wrote " << arguments->out << "/identified.yaml, fit.json and report.html\n";
  });
}

}  // namespace cartpole
