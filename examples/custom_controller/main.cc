// Validating a controller of your own against cartpole's Bullet plant, from outside the repository:
//   1. register it under a name, so scenario files can select it (`controller: {type: sliding_mode}`),
//      then load and run such a scenario like any other and write its run directory;
//   2. or hand a controller object straight to run_scenario(scenario, &controller).
//
// Usage: custom_controller [SCENARIO] [--model URDF] [--out DIR] [--set key.path=value ...]
//   SCENARIO  default: sliding_mode_balance.yaml beside this file
//   --model   the URDF to run on (default: the scenario's `model`, relative to the scenario file)
//   --out     the run directory of the registered run (default: custom_controller_run)
// Exit code 0 when both runs completed with the pole balanced, 3 when one did not, 1 on bad input.
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "cartpole/core/error.h"
#include "cartpole/run/scenario_run.h"
#include "cartpole/scenario/compiled_scenario.h"
#include "sliding_mode_controller.h"

namespace {

struct Arguments {
  std::string scenario = CUSTOM_CONTROLLER_SCENARIO;
  std::string out = "custom_controller_run";
  std::vector<std::string> overrides;  // for cartpole::compile_scenario, as `cartpole run --set`
};

Arguments parse_arguments(int argc, char** argv) {
  Arguments arguments;
  bool scenario_given = false;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw cartpole::Error(arg + ": expected a value after it");
      return argv[++i];
    };
    if (arg == "--model") {
      // compile_scenario resolves a relative model path against the scenario's directory; a path
      // given here is relative to the working directory instead.
      arguments.overrides.push_back("model=" + std::filesystem::absolute(value()).string());
    } else if (arg == "--out") {
      arguments.out = value();
    } else if (arg == "--set") {
      arguments.overrides.push_back(value());
    } else if (!arg.starts_with("-") && !scenario_given) {
      arguments.scenario = arg;
      scenario_given = true;
    } else {
      throw cartpole::Error("unknown argument '" + arg +
                            "' (usage: custom_controller [SCENARIO] [--model URDF] [--out DIR] [--set key=value])");
    }
  }
  return arguments;
}

// Balanced: the run went the whole duration and the pole ended inside the settling band.
bool balanced(const cartpole::ScenarioRun& run) {
  return run.result.status == cartpole::RunStatus::completed && run.metrics.find("settling_time").has_value();
}

void print_run(const cartpole::ScenarioRun& run) {
  const cartpole::BalanceMetrics& m = run.metrics;
  char settling[32] = "never";
  if (const std::optional<double> t = m.find("settling_time")) std::snprintf(settling, sizeof settling, "%.3f s", *t);
  std::printf("  status     %s at t = %.3f s%s%s\n", cartpole::to_string(run.result.status).c_str(),
              run.result.t_end, run.result.message.empty() ? "" : ": ", run.result.message.c_str());
  std::printf("  theta      peak %.4g rad, rms %.4g rad, settling time %s (band %.3g rad)\n", m.value("theta_peak_abs"),
              m.value("theta_rms"), settling, m.value("settling_band"));
  std::printf("  force      max %.4g N, integral F^2 %.4g N^2*s\n", m.value("force_max_abs"), m.value("force_sq_integral"));
  std::printf("  cart       x(end) %.4g m, max |x| %.4g m\n", m.value("cart_x_final"), m.value("cart_x_max_abs"));
  std::printf("  verdict    %s\n", balanced(run) ? "balanced" : "did not balance");
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const Arguments arguments = parse_arguments(argc, argv);

    // Way 1: a registered type. Registration comes before loading, since loading validates the
    // scenario's controller section against the registry (unknown fields are errors there).
    cartpole::controller_registry().add(example::sliding_mode_controller_type());
    std::string names;
    for (const std::string& name : cartpole::controller_registry().names()) names += (names.empty() ? "" : ", ") + name;
    std::printf("registered controller types: %s\n", names.c_str());

    const cartpole::CompiledScenario scenario = cartpole::compile_scenario(arguments.scenario, arguments.overrides);
    const cartpole::ScenarioRun registered = cartpole::run_scenario(scenario);
    cartpole::write_run_outputs(registered, arguments.out);
    std::printf("%s on %s, controller '%s' from the registry:\n", scenario.name().c_str(), registered.plant_label.c_str(),
                scenario.controller_type().c_str());
    print_run(registered);
    std::printf("  outputs    %s/{telemetry.csv, metrics.json, run.json, scenario.yaml}\n", arguments.out.c_str());

    // Way 2: a controller object, no registration needed for it (the scenario's controller section
    // still sets the control rate). Here the same surface without the cart term: the pole still
    // balances, but nothing brings the cart back. Its run is not written: the run directory's
    // scenario.yaml would describe the scenario's controller, not this object.
    example::SlidingModeConfig config;
    config.k_x = 0.0;
    config.k_x_dot = 0.0;
    example::SlidingModeController controller(config);
    const cartpole::ScenarioRun object = cartpole::run_scenario(scenario, &controller);
    std::printf("the same scenario, run_scenario(scenario, &controller) with an object without the cart term:\n");
    print_run(object);

    return balanced(registered) && balanced(object) ? 0 : 3;
  } catch (const cartpole::Error& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
}
