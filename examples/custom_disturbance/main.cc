// A disturbance kind of your own in a cartpole scenario, from outside the repository: register it
// (one line), then compile and run a scenario that names it like a built-in kind.
//
// Usage: custom_disturbance [SCENARIO] [--model URDF] [--set key.path=value ...]
// Exit code 0 when the run completed with the push recorded and the pole balanced, 3 when not,
// 1 on bad input (a bad field of the kind is refused like a built-in's, naming file and line).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "cartpole/core/error.h"
#include "cartpole/run/scenario_run.h"
#include "cartpole/scenario/compiled_scenario.h"
#include "pivot_torque.h"

int main(int argc, char** argv) {
  try {
    std::string scenario_path = CUSTOM_DISTURBANCE_SCENARIO;
    std::vector<std::string> overrides;
    for (int i = 1; i < argc; ++i) {
      const std::string arg = argv[i];
      if ((arg == "--model" || arg == "--set") && i + 1 < argc) {
        const std::string value = argv[++i];
        overrides.push_back(arg == "--set" ? value : "model=" + std::filesystem::absolute(value).string());
      } else if (!arg.starts_with("-")) {
        scenario_path = arg;
      } else {
        throw cartpole::Error("unknown argument '" + arg + "' (usage: custom_disturbance [SCENARIO] [--model URDF] [--set key=value])");
      }
    }
    cartpole::disturbance_registry().add(example::pivot_torque_disturbance());

    const cartpole::CompiledScenario scenario = cartpole::compile_scenario(scenario_path, overrides);
    const cartpole::ScenarioRun run = cartpole::run_scenario(scenario);
    const cartpole::Tape& tape = run.result.tape;
    // The push's magnitude (the tape's one disturbance column), and the largest |θ| while it acted.
    if (tape.disturbance_columns.size() != 1) throw cartpole::Error("expected one disturbance in " + scenario_path);
    double applied = 0.0, theta_peak = 0.0;
    for (std::size_t k = 0; k < tape.rows(); ++k) {
      if (tape.disturbance(k, 0) != 0.0) {
        applied = tape.disturbance(k, 0);
        theta_peak = std::max(theta_peak, std::abs(tape.true_state[k].theta));
      }
    }
    const bool balanced = run.result.status == cartpole::RunStatus::completed && applied != 0.0;
    std::printf("%s: status %s, %s = %.4g while it acted, peak |theta| then %.4g rad\n", scenario.name().c_str(),
                cartpole::to_string(run.result.status).c_str(), tape.disturbance_columns[0].c_str(), applied,
                theta_peak);
    return balanced ? 0 : 3;
  } catch (const cartpole::Error& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
}
