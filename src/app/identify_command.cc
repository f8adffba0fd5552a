#include "src/app/identify_command.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>

#include "cartpole/core/error.h"
#include "src/app/argument_checks.h"
#include "src/app/interruption.h"
#include "src/core/number_format.h"
#include "src/identify/experiment_design.h"
#include "src/identify/identification.h"
#include "src/identify/identification_outputs.h"

namespace cartpole {
namespace {

// Options of one mode only: given in the other, they are an error naming them.
void refuse_in_mode(const std::vector<CLI::Option*>& options, const std::string& why) {
  for (const CLI::Option* o : options) {
    if (o->count() > 0) throw Error(o->get_name() + ": " + why);
  }
}

void run_design(const identify::DesignOptions& design, const std::string& excitation) {
  identify::DesignOptions d = design;
  if (excitation == "chirp") {
    d.excitation = ExcitationSignal::chirp;
  } else if (excitation == "prbs") {
    d.excitation = ExcitationSignal::prbs;
  } else {
    throw Error("--excitation: expected chirp or prbs, got '" + excitation + "'");
  }
  const identify::DesignResult r = identify::design_experiment(d);
  std::cout << "wrote " << d.out << ": LQR on " << d.model_path << "'s nominal plus a " << excitation << " of "
            << format_audit_number(r.amplitude) << " N on the commanded force, " << format_double(d.duration) << " s\n"
            << "  amplitude " << (r.amplitude_given ? "given" : "chosen") << ": the linearized closed loop gives "
            << format_audit_number(r.linear_theta_per_newton) << " rad of |theta| per N; the designed run (Bullet, the model as given, "
            << r.runs << (r.runs == 1 ? " run" : " runs") << ") reaches max |theta| " << format_audit_number(r.max_theta)
            << " rad < --theta-bound " << format_double(d.theta_bound) << " rad\n"
            << "  next: cartpole run " << d.out << " --out RUN; cartpole identify --model " << d.model_path << " --log RUN --out FIT\n";
}

}  // namespace

void add_identify_command(CLI::App& app) {
  struct Arguments {
    identify::IdentifyOptions options;
    identify::DesignOptions design;
    std::string excitation = "chirp";
    bool design_mode = false;
    std::string out;
  };
  auto arguments = std::make_shared<Arguments>();
  identify::IdentifyOptions& o = arguments->options;
  identify::DesignOptions& d = arguments->design;
  CLI::App* command = app.add_subcommand(
      "identify", "Fit the model's masses, damping and friction to recorded experiments, or design one (docs/identification.md)");
  command->add_option("--model", o.model_path, "URDF of the rig (the starting point and the fixed values)")
      ->required()
      ->check(non_empty_path());
  CLI::Option* log = command->add_option("--log", o.logs, "A CSV log or a cartpole run directory (repeatable)")->check(non_empty_path());
  CLI::Option* holdout =
      command->add_option("--holdout", o.holdouts, "A log predicted with the fitted model but not fitted (repeatable; as --log)")
          ->check(non_empty_path());
  CLI::Option* fit =
      command->add_option("--fit", o.fit, "A parameter to fit (repeatable; default: cart.mass pole.com pole.inertia, dampings, frictions)");
  CLI::Option* fix =
      command->add_option("--fix", o.fix, "KEY=VALUE: hold a parameter at a known value (repeatable), e.g. pole.mass=0.118");
  command->add_option("--out", arguments->out, "Output directory (identified.yaml, fit.json, report.html); with --design the scenario file")
      ->required()
      ->check(non_empty_path());
  CLI::Option* segment = command->add_option("--segment", o.segment_seconds, "Multiple-shooting segment length [s] (default 0.25)");
  CLI::Option* loss = command->add_option("--loss", o.loss, "Robust loss per segment: none | huber | cauchy (default none)")
                          ->transform(CLI::CheckedTransformer(
                              std::map<std::string, identify::SegmentLoss>{{"none", identify::SegmentLoss::none},
                                                                           {"huber", identify::SegmentLoss::huber},
                                                                           {"cauchy", identify::SegmentLoss::cauchy}}));
  CLI::Option* loss_scale = command->add_option(
      "--loss-scale", o.loss_scale, "A segment's weighted RMS residual, in noise units, where --loss bends (default 3)");
  CLI::Option* max_delay =
      command->add_option("--max-delay-steps", o.max_delay_steps, "Largest input delay searched, physics steps (default 10)")
          ->check(whole_number_in(0, 1000));
  CLI::Option* gravity =
      command->add_option("--gravity", o.gravity, "Gravity [m/s²] for CSV logs (default 9.8; a run directory has its own)");
  CLI::Option* horizon = command->add_option("--horizon", o.replay_horizon, "Bullet replay horizon [s] (default 1)");
  CLI::Option* holdout_horizon =
      command->add_option("--holdout-horizon", o.holdout_horizon, "Prediction window of the held-out check [s] (default 2)");
  command->add_flag("--design", arguments->design_mode,
                    "Write an identification experiment (LQR plus an excitation on the force) to --out instead of fitting");
  CLI::Option* excitation =
      command->add_option("--excitation", arguments->excitation, "--design: chirp (0.2-5 Hz sweep) or prbs (default chirp)");
  CLI::Option* amplitude = command->add_option("--amplitude", d.amplitude, "--design: excitation amplitude [N] (default: chosen)");
  CLI::Option* theta_bound =
      command->add_option("--theta-bound", d.theta_bound, "--design: |theta| the experiment must stay below [rad] (default 0.1)");
  CLI::Option* duration = command->add_option("--duration", d.duration, "--design: experiment duration [s] (default 20)");
  CLI::Option* seed = command->add_option("--seed", d.seed, "--design: the scenario's seed (and the PRBS start) (default 1)")
                          ->check(whole_number_in(0, 1000000000));
  command->callback([arguments, log, holdout, fit, fix, segment, loss, loss_scale, max_delay, gravity, horizon, holdout_horizon, excitation, amplitude,
                     theta_bound, duration, seed] {
    if (arguments->design_mode) {
      refuse_in_mode({log, holdout, fit, fix, segment, loss, loss_scale, max_delay, gravity, horizon, holdout_horizon},
                     "not with --design (the design writes a scenario; identify its run afterwards with --log)");
      identify::DesignOptions& design = arguments->design;
      design.model_path = arguments->options.model_path;
      design.out = arguments->out;
      run_design(design, arguments->excitation);
      return;
    }
    refuse_in_mode({excitation, amplitude, theta_bound, duration, seed}, "only with --design (it sets the designed experiment)");
    identify::IdentifyOptions& options = arguments->options;
    if (options.logs.empty()) throw Error("--log: required, not given");
    options.should_stop = [] { return interrupted(); };
    if (max_delay->count() > 0 && std::find(options.fit.begin(), options.fit.end(), identify::kDelayKey) == options.fit.end()) {
      throw Error("--max-delay-steps: only with --fit input.delay (the range of the delay search)");
    }
    if (!(std::isfinite(options.segment_seconds) && options.segment_seconds > 0.0)) {
      throw Error("--segment: expected a duration > 0 s, got " + std::to_string(options.segment_seconds));
    }
    if (!(std::isfinite(options.loss_scale) && options.loss_scale > 0.0)) {
      throw Error("--loss-scale: expected a number > 0 (noise units), got " + format_double(options.loss_scale));
    }
    if (loss_scale->count() > 0 && options.loss == identify::SegmentLoss::none) {
      throw Error("--loss-scale: only with --loss huber or cauchy");
    }
    if (!(std::isfinite(options.gravity) && options.gravity > 0.0)) {
      throw Error("--gravity: expected a number > 0 m/s², got " + std::to_string(options.gravity));
    }
    if (!(std::isfinite(options.replay_horizon) && options.replay_horizon > 0.0)) {
      throw Error("--horizon: expected a duration > 0 s, got " + std::to_string(options.replay_horizon));
    }
    if (!(std::isfinite(options.holdout_horizon) && options.holdout_horizon > 0.0)) {
      throw Error("--holdout-horizon: expected a duration > 0 s, got " + std::to_string(options.holdout_horizon));
    }
    if (holdout_horizon->count() > 0 && options.holdouts.empty()) {
      throw Error("--holdout-horizon: only with --holdout (the window of the held-out check)");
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
