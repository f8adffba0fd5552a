// The `plugin` controller type through scenarios, as a user meets it: the example C plugin
// balancing the Bullet plant, and one bad plugin per failure mode (tests/data/plugins/), each a
// load error naming the scenario's file:line or a run that ends `diverged` with the message.
#include "controllers/plugin/plugin_controller.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cartpole/run/scenario_run.h"
#include "src/scenario/scenario.h"

namespace cartpole {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;
using ::testing::StartsWith;

std::string plugin(const std::string& name) { return std::string(CARTPOLE_TEST_PLUGIN_DIR) + "/lib" + name + ".so"; }

const std::string kExamplePlugin = plugin("linear_feedback_plugin");
const std::string kExampleScenario = "examples/plugin_controller/plugin_balance.yaml";

// The gains of the example scenario, as controller lines of write_scenario().
const std::vector<std::string> kExampleGains = {"k_x: 1.964", "k_x_dot: 2.984", "k_theta: 24.58",
                                                "k_theta_dot: 6.023"};

fs::path fresh_directory(const std::string& name) {
  const fs::path directory = fs::path(::testing::TempDir()) / "plugin_controller_test" / name;
  fs::remove_all(directory);
  fs::create_directories(directory);
  return directory;
}

// The line of `type: plugin` in write_scenario()'s files; controller line i is kControllerLine + 1 + i.
constexpr int kControllerLine = 7;

// A scenario in its own directory whose controller section is `type: plugin` followed by
// `controller_lines` (one key each).
std::string write_scenario(const std::string& name, const std::vector<std::string>& controller_lines) {
  const fs::path path = fresh_directory(name) / "scenario.yaml";
  std::ofstream out(path);
  out << "model: " << CARTPOLE_SOURCE_DIR << "/models/cartpole.urdf\n"
      << "plant: {engine: analytic, dt: 0.001}\n"
      << "initial_state: {theta: 0.1}\n"
      << "duration: 1\n"
      << "seed: 1\n"
      << "controller:\n"
      << "  type: plugin\n";  // line kControllerLine
  for (const std::string& line : controller_lines) out << "  " << line << "\n";
  return path.string();
}

std::string line_of(const std::string& scenario, int index, const std::string& key) {
  return scenario + ":" + std::to_string(kControllerLine + index + 1) + ": controller." + key;
}

std::string load_error(const std::string& scenario, const std::vector<std::string>& overrides = {}) {
  try {
    load_scenario(scenario, overrides);
  } catch (const Error& e) {
    return e.what();
  }
  ADD_FAILURE() << scenario << " loaded without an error";
  return "";
}

TEST(PluginControllerType, IsRegisteredWithItsLibraryField) {
  const ControllerType* type = controller_registry().find("plugin");
  ASSERT_NE(type, nullptr);
  ASSERT_EQ(type->fields.size(), 1u);
  EXPECT_EQ(type->fields[0].name, "library");
  EXPECT_FALSE(type->fields[0].default_text.has_value());
}

// --- The example plugin -------------------------------------------------------------------------

TEST(ExamplePlugin, BalancesTheBulletPlantFromTheShippedScenario) {
  const ScenarioRun run =
      run_scenario(load_scenario(kExampleScenario, {"controller.library=" + kExamplePlugin}));
  ASSERT_EQ(run.result.status, RunStatus::completed) << run.result.message;
  EXPECT_DOUBLE_EQ(run.result.t_end, 10.0);
  const Tape& tape = run.result.tape;
  const JointState& last = tape.true_state.back();
  EXPECT_LT(std::abs(last.theta), 1e-4);
  EXPECT_LT(std::abs(last.x), 1e-2);  // the gains also regulate the cart
  // The channels are the four terms of F = k_x x + k_x_dot x_dot + k_theta theta + k_theta_dot theta_dot.
  ASSERT_EQ(tape.controller_channels,
            (std::vector<std::string>{"force_x", "force_x_dot", "force_theta", "force_theta_dot"}));
  const size_t row = 100;
  const SensedState& s = tape.sensed[row];
  EXPECT_DOUBLE_EQ(tape.controller(row, 0), 1.964 * s.x);
  EXPECT_DOUBLE_EQ(tape.controller(row, 2), 24.58 * s.theta);
  EXPECT_NEAR(tape.force_command[row],
              tape.controller(row, 0) + tape.controller(row, 1) + tape.controller(row, 2) + tape.controller(row, 3),
              1e-12);
  EXPECT_GT(tape.force_command[0], 2.0);  // theta0 > 0: the first push is toward +x
}

void expect_identical_tapes(const Tape& a, const Tape& b) {
  ASSERT_EQ(a.rows(), b.rows());
  EXPECT_EQ(a.force_command, b.force_command);
  EXPECT_EQ(a.controller_values, b.controller_values);
  for (size_t i = 0; i < a.rows(); ++i) {
    ASSERT_EQ(a.true_state[i].theta, b.true_state[i].theta) << "row " << i;
    ASSERT_EQ(a.true_state[i].x, b.true_state[i].x) << "row " << i;
  }
}

TEST(ExamplePlugin, TwoRunsGiveIdenticalTapes) {
  const Scenario scenario = load_scenario(kExampleScenario, {"controller.library=" + kExamplePlugin, "duration=2"});
  // Each run of the recipe gets a fresh instance...
  const ScenarioRun first = run_scenario(scenario);
  const ScenarioRun second = run_scenario(scenario);
  ASSERT_EQ(first.result.status, RunStatus::completed) << first.result.message;
  expect_identical_tapes(first.result.tape, second.result.tape);
  // ...and one instance run twice is reset in between.
  std::unique_ptr<Controller> controller = scenario.controller->make();
  const ScenarioRun third = run_scenario(scenario, *controller);
  const ScenarioRun fourth = run_scenario(scenario, *controller);
  expect_identical_tapes(first.result.tape, third.result.tape);
  expect_identical_tapes(first.result.tape, fourth.result.tape);
}

// A campaign's identity covers the plugin library its runs load (scenario_input_files()).
TEST(ExamplePlugin, TheLibraryIsAFileTheRunReads) {
  std::vector<std::string> lines = {"library: " + kExamplePlugin};
  lines.insert(lines.end(), kExampleGains.begin(), kExampleGains.end());
  const std::string scenario = write_scenario("input_files", lines);
  const std::vector<std::string> files = scenario_input_files(load_scenario(scenario));
  ASSERT_EQ(files.size(), 3u);
  EXPECT_EQ(files[2], fs::path(kExamplePlugin).lexically_normal().string());
}

TEST(ExamplePlugin, LibraryIsRelativeToTheScenarioAndResolvedAbsolute) {
  std::vector<std::string> lines = {"library: lib/liblinear_feedback_plugin.so"};
  lines.insert(lines.end(), kExampleGains.begin(), kExampleGains.end());
  const std::string scenario = write_scenario("relative_library", lines);
  const fs::path copied = fs::path(scenario).parent_path() / "lib" / "liblinear_feedback_plugin.so";
  fs::create_directories(copied.parent_path());
  fs::copy_file(kExamplePlugin, copied);
  const Scenario loaded = load_scenario(scenario);
  EXPECT_EQ(loaded.resolved["controller"]["library"].as<std::string>(), fs::absolute(copied).lexically_normal().string());
  EXPECT_EQ(loaded.resolved["controller"]["k_theta"].as<std::string>(), "24.58");
  EXPECT_EQ(run_scenario(loaded).result.status, RunStatus::completed);
}

// --- Load errors: the scenario's file:line -------------------------------------------------------

TEST(PluginLoadErrors, MissingLibraryNamesThePathTriedAndTheLoaderError) {
  const std::string scenario = write_scenario("missing_library", {"library: lib/libnot_built.so"});
  const std::string tried = (fs::path(scenario).parent_path() / "lib" / "libnot_built.so").string();
  const std::string message = load_error(scenario);
  EXPECT_THAT(message, StartsWith(line_of(scenario, 0, "library") + ": cannot load controller plugin library '" +
                                  tried + "': "));
  EXPECT_THAT(message, HasSubstr("No such file or directory"));  // dlerror()'s reason
}

TEST(PluginLoadErrors, MissingLibraryFromTheCommandLineNamesTheOverride) {
  const std::string message = load_error(kExampleScenario, {"controller.library=/nonexistent/libmine.so"});
  EXPECT_THAT(message, StartsWith(kExampleScenario +
                                  ": --set controller.library: cannot load controller plugin library "
                                  "'/nonexistent/libmine.so': "));
}

TEST(PluginLoadErrors, MissingLibraryKeyIsAnError) {
  const std::string scenario = write_scenario("no_library_key", {});
  EXPECT_EQ(load_error(scenario), scenario +
                                      ": controller.library: missing; controller type 'plugin' needs the path of "
                                      "the plugin's shared library (relative to the scenario file)");
}

TEST(PluginLoadErrors, UnknownParameterNamesItsScenarioLine) {
  const std::string scenario = write_scenario(
      "unknown_parameter", {"library: " + kExamplePlugin, "k_x: 1.964", "k_x_dot: 2.984", "k_thta: 24.58"});
  EXPECT_EQ(load_error(scenario), line_of(scenario, 3, "k_thta") + ": rejected by controller plugin '" +
                                      kExamplePlugin +
                                      "': unknown parameter 'k_thta'; known: k_x, k_x_dot, k_theta, k_theta_dot");
}

TEST(PluginLoadErrors, BadParameterValueNamesItsScenarioLine) {
  const std::string scenario = write_scenario(
      "bad_value", {"library: " + kExamplePlugin, "k_x: 1.964", "k_x_dot: 2.984", "k_theta: fast", "k_theta_dot: 6"});
  EXPECT_EQ(load_error(scenario), line_of(scenario, 3, "k_theta") + ": rejected by controller plugin '" +
                                      kExamplePlugin + "': k_theta: expected a finite number, got 'fast'");
}

TEST(PluginLoadErrors, MissingSymbolIsNamed) {
  const std::string library = plugin("missing_update_symbol");
  const std::string scenario = write_scenario("missing_symbol", {"library: " + library});
  const std::string message = load_error(scenario);
  EXPECT_THAT(message, StartsWith(line_of(scenario, 0, "library") + ": controller plugin '" + library +
                                  "' is missing the symbol 'cartpole_plugin_update'"));
  EXPECT_THAT(message, HasSubstr("undefined symbol: cartpole_plugin_update"));  // dlerror()'s text
}

TEST(PluginLoadErrors, AbiVersionMismatchSaysExpectedAndFound) {
  const std::string library = plugin("abi_version_mismatch");
  const std::string scenario = write_scenario("abi_mismatch", {"library: " + library});
  EXPECT_EQ(load_error(scenario), line_of(scenario, 0, "library") + ": controller plugin '" + library +
                                      "' was built for plugin ABI version 3, expected version 1 to 2 (rebuild "
                                      "it against this cartpole's cartpole/controller_plugin.h)");
}

TEST(PluginLoadErrors, SomeButNotAllRunStateEntryPointsAreNamed) {
  const std::string library = plugin("state_entry_points_incomplete");
  const std::string scenario = write_scenario("state_incomplete", {"library: " + library});
  EXPECT_EQ(load_error(scenario), line_of(scenario, 0, "library") + ": controller plugin '" + library +
                                      "' exports some of the run-state entry points but not cartpole_plugin_save_state, "
                                      "cartpole_plugin_load_state (a plugin that saves its state exports all three, one "
                                      "that cannot exports none)");
}

// Run states: the example plugin (ABI version 2) saves its state, and a run continued from one is
// the rest of the uninterrupted run bit for bit; a version 1 plugin still runs, and a run that
// needs its state says it cannot.
TEST(PluginRunState, ExamplePluginContinuesBitIdentical) {
  std::vector<std::string> lines = kExampleGains;
  lines.insert(lines.begin(), "library: " + kExamplePlugin);
  const std::string scenario = write_scenario("run_state", lines);
  const std::vector<std::string> noisy = {"plant.engine=bullet", "sensors.theta.noise_std=0.001", "duration=2"};
  const ScenarioRun whole = run_scenario(load_scenario(scenario, noisy));
  ASSERT_EQ(whole.result.status, RunStatus::completed) << whole.result.message;
  std::vector<RunState> states;
  RunStateOptions capture;
  capture.capture = StateCapture{{733}, [&](const RunState& s) { states.push_back(s); }};
  run_scenario(load_scenario(scenario, noisy), nullptr, capture);
  ASSERT_EQ(states.size(), 1u);
  EXPECT_EQ(states[0].controller.values.size(), 8u);  // 4 plugin values, 4 channels
  RunStateOptions from;
  from.from = &states[0];
  const ScenarioRun rest = run_scenario(load_scenario(scenario, noisy), nullptr, from);
  const Tape& a = whole.result.tape;
  const Tape& b = rest.result.tape;
  ASSERT_EQ(b.rows() + 733, a.rows());
  for (size_t i = 0; i < b.rows(); ++i) {
    ASSERT_EQ(b.true_state[i].theta, a.true_state[i + 733].theta) << "row " << i + 733;
    ASSERT_EQ(b.force_applied[i], a.force_applied[i + 733]) << "row " << i + 733;
    for (size_t c = 0; c < 4; ++c) ASSERT_EQ(b.controller_values[i * 4 + c], a.controller_values[(i + 733) * 4 + c]);
  }
}

TEST(PluginRunState, AVersion1PluginRunsButCannotSaveItsState) {
  const std::string scenario = write_scenario("abi_1", {"library: " + plugin("abi_version_1")});
  const ScenarioRun run = run_scenario(load_scenario(scenario));
  EXPECT_EQ(run.result.status, RunStatus::fell);  // F = 0 from 0.1 rad
  RunStateOptions capture;
  capture.capture = StateCapture{{10}, [](const RunState&) {}};
  try {
    run_scenario(load_scenario(scenario), nullptr, capture);
    ADD_FAILURE() << "a state was captured from a plugin that cannot save one";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), "controller 'plugin' cannot save its state (it keeps no snapshot)");
  }
}

TEST(PluginLoadErrors, CreateFailureCarriesThePluginsLoggedText) {
  const std::string library = plugin("create_fails");
  const std::string scenario = write_scenario("create_fails", {"library: " + library});
  EXPECT_EQ(load_error(scenario), line_of(scenario, 0, "library") + ": controller plugin '" + library +
                                      "': create() failed: cannot read the calibration table; no instance made");
}

TEST(PluginLoadErrors, ChannelNameThatIsNotSnakeCaseIsAnError) {
  const std::string library = plugin("bad_channel_name");
  const std::string scenario = write_scenario("bad_channel_name", {"library: " + library});
  EXPECT_EQ(load_error(scenario), line_of(scenario, 0, "library") + ": controller plugin '" + library +
                                      "': channel 0 is named 'Force (N)'; channel names must be snake_case ASCII "
                                      "(a-z, 0-9, _, starting with a letter)");
}

// --- Run-time failures: status `diverged` with the message ---------------------------------------

ScenarioRun run_with(const std::string& defect) {
  return run_scenario(load_scenario(write_scenario(defect, {"library: " + plugin(defect)})));
}

TEST(PluginRunFailures, UpdateErrorEndsTheRunWithThePluginsTextAndTheTime) {
  const ScenarioRun run = run_with("update_reports_error");
  EXPECT_EQ(run.result.status, RunStatus::diverged);
  EXPECT_EQ(run.result.t_end, 0.25);
  EXPECT_EQ(run.result.message, "controller plugin '" + plugin("update_reports_error") +
                                    "' at t = 0.25 s: update() reported an error: state estimator lost track");
}

TEST(PluginRunFailures, NonFiniteForceEndsTheRunNamingTheValueAndTheTime) {
  const ScenarioRun run = run_with("returns_nan_force");
  EXPECT_EQ(run.result.status, RunStatus::diverged);
  EXPECT_EQ(run.result.t_end, 0.25);
  EXPECT_EQ(run.result.message, "controller plugin '" + plugin("returns_nan_force") +
                                    "' at t = 0.25 s: update() returned a non-finite force F = nan N");
  // The force up to the fault was the plugin's (zero); nothing non-finite reached the plant.
  for (double f : run.result.tape.force_applied) ASSERT_EQ(f, 0.0);
}

TEST(PluginRunFailures, ResetErrorEndsTheRunAtItsStart) {
  const ScenarioRun run = run_with("reset_reports_error");
  EXPECT_EQ(run.result.status, RunStatus::diverged);
  EXPECT_EQ(run.result.t_end, 0.0);
  EXPECT_EQ(run.result.message, "controller plugin '" + plugin("reset_reports_error") +
                                    "' at t = 0 s: reset() reported an error: actuator handshake refused");
}

// --- The command line: exit 1 for a load error, 3 for a run that ends early -----------------------

struct CommandResult {
  int exit_code = -1;
  std::string err;
};

CommandResult run_cartpole(const std::string& arguments, const fs::path& directory) {
  const fs::path err = directory / "stderr.txt";
  const std::string command = std::string(CARTPOLE_BINARY) + " " + arguments + " --quiet >/dev/null 2>" + err.string();
  const int status = std::system(command.c_str());
  CommandResult result;
  if (status != -1 && WIFEXITED(status)) result.exit_code = WEXITSTATUS(status);
  std::ifstream in(err);
  std::stringstream text;
  text << in.rdbuf();
  result.err = text.str();
  return result;
}

TEST(PluginCommandLine, MissingLibraryExitsWithOne) {
  const fs::path directory = fresh_directory("cli_missing_library");
  const CommandResult result = run_cartpole("run " + kExampleScenario + " --out " + (directory / "out").string() +
                                                " --set controller.library=/nonexistent/libmine.so",
                                            directory);
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_THAT(result.err, HasSubstr("--set controller.library: cannot load controller plugin library "
                                    "'/nonexistent/libmine.so'"));
}

TEST(PluginCommandLine, NonFiniteForceExitsWithThreeAndWritesTheOutputs) {
  const std::string scenario = write_scenario("cli_nan_force", {"library: " + plugin("returns_nan_force")});
  const fs::path out = fs::path(scenario).parent_path() / "out";
  const CommandResult result = run_cartpole("run " + scenario + " --out " + out.string(), out.parent_path());
  EXPECT_EQ(result.exit_code, 3) << result.err;
  std::ifstream metrics(out / "metrics.json");
  std::stringstream text;
  text << metrics.rdbuf();
  EXPECT_THAT(text.str(), HasSubstr("\"diverged\""));
}

TEST(PluginCommandLine, ExampleScenarioRunsToCompletion) {
  const fs::path directory = fresh_directory("cli_example");
  const CommandResult result = run_cartpole("run " + kExampleScenario + " --out " + (directory / "out").string() +
                                                " --set controller.library=" + kExamplePlugin,
                                            directory);
  EXPECT_EQ(result.exit_code, 0) << result.err;
}

std::string read_text(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

int shell(const std::string& command) {
  const int status = std::system(command.c_str());
  return status != -1 && WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// A plugin that prints to stdout (tests/data/plugins/prints_to_stdout.c): its text goes to stderr,
// so `campaign show` prints a scenario that loads again, and `run` prints nothing of it on stdout.
TEST(PluginCommandLine, APluginsPrintingGoesToStderrNeverIntoADataOutput) {
  const std::string scenario = write_scenario("cli_prints", {"library: " + plugin("prints_to_stdout")});
  const fs::path dir = fs::path(scenario).parent_path();
  std::ofstream(dir / "campaign.yaml") << "base: scenario.yaml\nseed: 1\nvary:\n  - key: initial_state.theta\n"
                                          "    values: [0.05, 0.1]\n";
  const std::string binary = CARTPOLE_BINARY;
  const std::string in_dir = "cd " + dir.string() + " && ";
  ASSERT_EQ(shell(in_dir + binary + " campaign campaign.yaml --out out --workers 2 >campaign.out 2>campaign.err"), 0)
      << read_text(dir / "campaign.err");
  EXPECT_THAT(read_text(dir / "campaign.out"), Not(HasSubstr("PLUGIN-STDOUT")));
  EXPECT_THAT(read_text(dir / "campaign.out"), HasSubstr("pass rate"));  // its own output stays on stdout
  EXPECT_THAT(read_text(dir / "campaign.err"), HasSubstr("PLUGIN-STDOUT first update"));

  ASSERT_EQ(shell(in_dir + binary + " campaign show out --run 1 >show.yaml 2>show.err"), 0) << read_text(dir / "show.err");
  const std::string shown = read_text(dir / "show.yaml");
  EXPECT_THAT(shown, StartsWith("# Run 1 of campaign"));
  EXPECT_THAT(shown, Not(HasSubstr("PLUGIN-STDOUT")));
  EXPECT_THAT(read_text(dir / "show.err"), HasSubstr("PLUGIN-STDOUT create, control period 0.001 s"));
  EXPECT_THAT(read_text(dir / "show.err"), HasSubstr("PLUGIN-STDOUT destroy"));
  EXPECT_EQ(load_scenario((dir / "show.yaml").string()).initial_state.theta, 0.1);

  ASSERT_EQ(shell(in_dir + binary + " run scenario.yaml --out run >run.out 2>run.err"), 3) << read_text(dir / "run.err");
  EXPECT_THAT(read_text(dir / "run.out"), Not(HasSubstr("PLUGIN-STDOUT")));
  EXPECT_THAT(read_text(dir / "run.out"), HasSubstr("status     fell"));
  EXPECT_THAT(read_text(dir / "run.err"), HasSubstr("PLUGIN-STDOUT first update"));
}

}  // namespace
}  // namespace cartpole
