// The catalogue of bad command lines: each case gives one wrong argument to one subcommand and
// expects exit 1 with a message naming the option (or argument) and what was wrong; never a
// crash, never exit 0. Its completeness test walks the real command-line parser: every
// subcommand has a case, and so has every option or argument that takes a value.
#include <CLI/CLI.hpp>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <string>
#include <vector>

#include "src/app/commands.h"
#include "tests/support/cartpole_command.h"
#include "tests/support/temp_files.h"

namespace cartpole {
namespace {

namespace fs = std::filesystem;

struct BadCommandLine {
  std::string name;       // of the test case: the defect
  std::string covers;     // "run --out", "run <scenario>", or "run" for the subcommand itself
  std::string arguments;  // shell text; OUT: a fresh scratch path, GOOD: a good run directory
  std::vector<std::string> message_parts;
};
void PrintTo(const BadCommandLine& c, std::ostream* os) { *os << c.arguments; }

void replace_all(std::string& text, const std::string& placeholder, const std::string& value) {
  for (size_t at = text.find(placeholder); at != std::string::npos; at = text.find(placeholder, at + value.size())) {
    text.replace(at, placeholder.size(), value);
  }
}

class BadCommandLineTest : public ::testing::TestWithParam<BadCommandLine> {
 public:
  // A short good run, for the commands that read one (plot, render, report).
  static void SetUpTestSuite() {
    // One per process: ctest runs the cases as parallel processes.
    good_run_ = (fs::path(::testing::TempDir()) / ("bad_command_lines_good_run_" + std::to_string(::getpid()))).string();
    fs::remove_all(good_run_);
    const testing::CommandResult r =
        testing::run_cartpole("run scenarios/lqr_balance.yaml --set duration=0.01 --quiet --out " + good_run_);
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }

 protected:
  static void TearDownTestSuite() { fs::remove_all(good_run_); }
  static std::string good_run_;
};
std::string BadCommandLineTest::good_run_;

TEST_P(BadCommandLineTest, ExitsOneWithAClearMessage) {
  const BadCommandLine& c = GetParam();
  if ((c.covers.rfind("render", 0) == 0 && !CARTPOLE_WITH_RENDER) || (c.covers.rfind("plot", 0) == 0 && !CARTPOLE_WITH_PLOTS)) {
    GTEST_SKIP() << "this build has no " << c.covers;
  }
  const fs::path out = fs::path(::testing::TempDir()) / ("bad_command_line_" + c.name);
  fs::remove_all(out);
  std::string arguments = c.arguments;
  replace_all(arguments, "OUT", out.string());
  replace_all(arguments, "GOOD", good_run_);
  const std::vector<std::string> good_run_before = testing::directory_listing(good_run_);
  const testing::CommandResult r = testing::run_cartpole(arguments);
  EXPECT_EQ(r.exit_code, 1) << arguments << "\n" << r.output;
  for (const std::string& part : c.message_parts) {
    EXPECT_NE(r.output.find(part), std::string::npos) << "missing '" << part << "' in: " << r.output;
  }
  EXPECT_EQ(r.output.find("terminate called"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out)) << "a bad command line must not write " << out;
  EXPECT_EQ(testing::directory_listing(good_run_), good_run_before) << "a bad command line must not write into " << good_run_;
}

const std::string kRun = "scenarios/lqr_balance.yaml";
const std::string kCampaign = "campaigns/mismatch_pole.yaml";

const std::vector<BadCommandLine>& bad_command_lines() {
  static const std::vector<BadCommandLine> catalogue = {
      // The tool itself.
      {"no_subcommand", "", "", {"error: expected a command, got none; the commands are campaign, check"}},
      {"unknown_subcommand", "", "fly", {"error: unknown command 'fly'; the commands are campaign, check"}},
      // run
      {"run_unknown_option", "run", "run " + kRun + " --out OUT --fast",
       {"error: --fast: not an option of 'cartpole run' (cartpole run --help)"}},
      {"run_extra_argument", "run", "run " + kRun + " another.yaml --out OUT",
       {"error: 'another.yaml': an extra argument, which 'cartpole run' does not take"}},
      {"run_flag_given_a_value", "run", "run " + kRun + " --out OUT --plots=maybe",
       {"error: --plots: expected no value (it is a flag), got 'maybe'"}},
      {"run_without_scenario", "run <scenario>", "run --out OUT", {"error: scenario: required, not given (cartpole run --help)"}},
      {"run_scenario_is_a_device", "run <scenario>", "run /dev/zero --out OUT",
       {"error: /dev/zero: cannot open scenario file: not a regular file (a device, FIFO or socket)"}},
      {"run_scenario_is_a_directory", "run <scenario>", "run scenarios --out OUT", {"error: scenarios: cannot open scenario file: it is a directory"}},
      {"run_without_out", "run --out", "run " + kRun, {"error: --out: required, not given"}},
      {"run_out_is_a_file", "run --out", "run " + kRun + " --out README.md", {"error: README.md: cannot create the output directory"}},
      {"run_set_without_value", "run --set", "run " + kRun + " --out OUT --set", {"error: --set: expected a value, got none"}},
      {"run_set_file_missing", "run --set", "run " + kRun + " --out OUT --set model_overrides=@no_such_overrides.yaml",
       {"error: --set model_overrides=@no_such_overrides.yaml: no_such_overrides.yaml: cannot open --set value file: no such file"}},
      {"run_set_file_not_yaml", "run --set",
       "run " + kRun + " --out OUT --set model_overrides=@tests/data/scenarios/comma_at_the_start_of_a_line.yaml",
       {"error: --set model_overrides=@tests/data/scenarios/comma_at_the_start_of_a_line.yaml: "
        "tests/data/scenarios/comma_at_the_start_of_a_line.yaml: malformed YAML"}},
      {"run_set_file_not_a_mapping", "run --set", "run " + kRun + " --out OUT --set model_overrides=@tests/data/identify/good_log.csv",
       {"error: --set model_overrides=@tests/data/identify/good_log.csv: tests/data/identify/good_log.csv: expected a "
        "mapping of --set value keys at the top"}},
      {"run_set_file_without_name", "run --set", "run " + kRun + " --out OUT --set model_overrides=@",
       {"error: --set model_overrides=@: expected a file name after '@'"}},
      {"run_package_path_missing", "run --package-path", "run " + kRun + " --out OUT --video --package-path no/such/dir",
       {"error: --package-path no/such/dir: no such directory"}},
      {"run_package_path_without_video", "run --package-path", "run " + kRun + " --out OUT --package-path tests/data",
       {"error: --package-path: only with a video (--video, or outputs.video.enabled in the scenario)"}},
      {"run_check_golden_missing", "run --check", "run " + kRun + " --out OUT --check no_such_golden.json",
       {"error: no_such_golden.json: cannot open golden file: no such file"}},
      {"run_update_golden_missing", "run --update-golden", "run " + kRun + " --out OUT --update-golden no_such_golden.json",
       {"error: no_such_golden.json: cannot open golden file: no such file"}},
      {"run_video_over_the_runs_metrics", "run --video", "run " + kRun + " --out GOOD --video GOOD/metrics.json",
       {"--video ", "/metrics.json: that is the run directory's own metrics.json: write the output elsewhere"}},
      {"run_check_empty", "run --check", "run " + kRun + " --out OUT --check ''", {"--check: expected a path, got an empty one"}},
      {"run_out_empty", "run --out", "run " + kRun + " --out ''", {"--out: expected a path, got an empty one"}},
      {"run_out_name_too_long", "run --out", "run " + kRun + " --out OUT" + std::string(300, 'x'), {"xxx: File name too long"}},
      {"run_threads_zero", "run --threads", "run " + kRun + " --out OUT --video --threads 0",
       {"error: --threads: expected a whole number from 1 to 256, got '0'"}},
      {"run_threads_too_many", "run --threads", "run " + kRun + " --out OUT --video --threads 257",
       {"error: --threads: expected a whole number from 1 to 256, got '257'"}},
      {"run_threads_without_video", "run --threads", "run " + kRun + " --out OUT --threads 2",
       {"error: --threads 2: the video's render threads apply only with --video (or outputs.video.enabled)"}},
      {"run_threads_not_a_number", "run --threads", "run " + kRun + " --out OUT --video --threads all", {"--threads", "all"}},
      {"run_video_path_in_missing_directory", "run --video", "run " + kRun + " --out OUT --video no/such/dir/v.mp4",
       {"error: --video no/such/dir/v.mp4: no directory 'no/such/dir' to write it in"}},
      {"run_save_state_between_two_steps", "run --save-state-at", "run " + kRun + " --out OUT --save-state-at 0.0005 OUT.state",
       {"error: --save-state-at 0.0005: a state is saved at the start of a physics step (plant.dt 0.001 s): use 0 or 0.001"}},
      {"run_save_state_time_not_a_number", "run --save-state-at", "run " + kRun + " --out OUT --save-state-at soon OUT.state",
       {"error: --save-state-at soon: expected a time in seconds, got 'soon'"}},
      {"run_save_state_after_the_end", "run --save-state-at", "run " + kRun + " --out OUT --save-state-at 11 OUT.state",
       {"error: --save-state-at 11: expected a time from 0 to the run's duration, 10 s, got 11"}},
      {"run_save_state_without_file", "run --save-state-at", "run " + kRun + " --out OUT --save-state-at 1", {"--save-state-at"}},
      {"run_save_state_in_missing_directory", "run --save-state-at", "run " + kRun + " --out OUT --save-state-at 1 no/such/dir/s.json",
       {"error: --save-state-at 1 no/such/dir/s.json: no directory 'no/such/dir' to write it in"}},
      {"run_save_state_over_the_runs_metrics", "run --save-state-at", "run " + kRun + " --out GOOD --save-state-at 1 GOOD/metrics.json",
       {"error: --save-state-at 1 ", "metrics.json: that is the run directory's own metrics.json"}},
      {"run_from_state_missing", "run --from-state", "run " + kRun + " --out OUT --from-state no_such_state.json",
       {"error: no_such_state.json: cannot open run state file"}},
      {"run_from_state_not_a_state", "run --from-state", "run " + kRun + " --out OUT --from-state tests/golden/lqr_balance.json",
       {"error: tests/golden/lqr_balance.json: not a cartpole run state"}},
      {"run_from_state_empty", "run --from-state", "run " + kRun + " --out OUT --from-state ''", {"--from-state: expected a path, got an empty one"}},
      // check
      {"check_unknown_option", "check", "check tests/data/run_directories/metrics_missing --golden x --strict", {"--strict"}},
      {"check_without_run_directory", "check <run_dir>", "check --golden tests/golden/lqr_balance.json",
       {"error: run_dir: required, not given"}},
      {"check_without_golden", "check --golden", "check OUT", {"error: --golden: required, not given"}},
      {"check_golden_is_a_device", "check --golden", "check GOOD --golden /dev/zero",
       {"error: /dev/zero: cannot open golden file: not a regular file"}},
      {"check_golden_missing", "check --golden", "check tests/data/run_directories/metrics_missing --golden no_such.json",
       {"no_such.json"}},
      {"check_junit_over_the_runs_model", "check --junit",
       "check GOOD --golden tests/golden/lqr_balance.json --junit GOOD/model/cartpole.urdf",
       {"that is the run directory's own model/ (the copy of the model the run used)"}},
      {"check_junit_in_missing_directory", "check --junit",
       "check tests/data/run_directories/metrics_missing --golden tests/golden/lqr_balance.json --junit no/such/dir/j.xml",
       {"error: --junit no/such/dir/j.xml: no directory 'no/such/dir' to write it in"}},
      {"check_junit_with_update", "check --junit", "check GOOD --golden tests/golden/lqr_balance.json --update --junit OUT",
       {"error: --junit: not with --update (--update rewrites the golden and checks nothing"}},
      // check-model
      {"check_model_unknown_option", "check-model", "check-model models/cartpole.urdf --verbose", {"--verbose"}},
      {"check_model_without_file", "check-model <file>", "check-model", {"error: file: required, not given"}},
      {"check_model_file_is_a_device", "check-model <file>", "check-model /dev/zero",
       {"error: /dev/zero: cannot open URDF file: not a regular file"}},
      {"check_model_file_missing", "check-model <file>", "check-model no_such.urdf", {"no_such.urdf"}},
      {"check_model_unknown_cart_joint", "check-model --cart-joint", "check-model models/cartpole.urdf --cart-joint slider",
       {"slider"}},
      {"check_model_unknown_pole_joint", "check-model --pole-joint", "check-model models/cartpole.urdf --pole-joint hinge2",
       {"hinge2"}},
      {"check_model_unknown_engine", "check-model --engine", "check-model models/cartpole.urdf --engine bulet",
       {"bulet", "did you mean 'bullet'"}},
      {"check_model_unknown_integrator", "check-model --integrator", "check-model models/cartpole.urdf --integrator euler",
       {"euler"}},
      {"check_model_dt_not_a_number", "check-model --dt", "check-model models/cartpole.urdf --dt fast",
       {"error: --dt: expected a number, got 'fast'"}},
      {"check_model_dt_zero", "check-model --dt", "check-model models/cartpole.urdf --dt 0",
       {"--dt: expected a physics step from 1e-09 to 1 s, got 0"}},
      {"check_model_dt_below_a_nanosecond", "check-model --dt", "check-model models/cartpole.urdf --dt 1e-300",
       {"--dt: expected a physics step from 1e-09 to 1 s, got 1e-300"}},
      // list
      {"list_unknown_option", "list", "list --all", {"--all"}},
      {"list_unknown_kind", "list <kind>", "list controlers",
       {"error: list: unknown kind 'controlers' (did you mean 'controllers'?); expected controllers, engines, "
        "disturbances, metrics, distributions, sections or all"}},
      {"list_distribution_kind_misspelt", "list <kind>", "list distribution",
       {"error: list: unknown kind 'distribution' (did you mean 'distributions'?)"}},
      {"list_unknown_format", "list --format", "list --format html", {"error: --format: expected one of text, markdown, got 'html'"}},
      {"list_extra_argument", "list", "list engines metrics", {"error: 'metrics': an extra argument, which 'cartpole list' does not take"}},
      // margins
      {"margins_unknown_option", "margins", "margins " + kRun + " --out OUT --fast",
       {"error: --fast: not an option of 'cartpole margins'"}},
      {"margins_without_scenario", "margins <scenario>", "margins --out OUT", {"error: scenario: required, not given"}},
      {"margins_without_out", "margins --out", "margins " + kRun, {"error: --out: required, not given"}},
      {"margins_unknown_margin", "margins --only", "margins " + kRun + " --out OUT --only dealy",
       {"error: --only: 'dealy' is not a margin of scenarios/lqr_balance.yaml (did you mean 'delay'?); its margins are "
        "delay, gain_down, gain_up, theta_noise, pole_mass, pole_com, cart_friction"}},
      {"margins_tolerance_too_large", "margins --tolerance", "margins " + kRun + " --out OUT --tolerance 0.7",
       {"error: --tolerance: expected a fraction of the bracket above 0 and below 0.5, got 0.7"}},
      {"margins_workers_zero", "margins --workers", "margins " + kRun + " --out OUT --workers 0",
       {"error: --workers: expected a whole number from 1 to 4096, got '0'"}},
      {"margins_set_unknown_key", "margins --set", "margins " + kRun + " --out OUT --set duraton=1", {"duraton"}},
      {"margins_bracket_without_upper", "margins --bracket", "margins " + kRun + " --out OUT --bracket delay=0.1",
       {"error: --bracket: expected NAME=LOWER:UPPER such as delay=0:0.1, got 'delay=0.1'"}},
      {"margins_bracket_reversed", "margins --bracket", "margins " + kRun + " --out OUT --bracket gain_up=5:2",
       {"error: --bracket gain_up: expected LOWER < UPPER, got 5 and 2"}},
      // A bracket whose ends both pass: the two results, exit 1 (after 5 short runs).
      {"margins_bracket_both_ends_pass", "margins --bracket",
       "margins " + kRun + " --out OUT --set duration=0.5 --only theta_noise --bracket theta_noise=0:0.001",
       {"error: 1 of 1 margin searches found no boundary, so nothing was written", "theta_noise: both ends pass (0: completed; 0.001: completed)"}},
      // A bracket whose runs the scenario refuses: the margin, then the scenario's own message.
      {"margins_bracket_beyond_the_run", "margins --bracket", "margins " + kRun + " --out OUT --only delay --bracket delay=0:100",
       {"error: margin 'delay': scenarios/lqr_balance.yaml: --set sensors.x.delay: a delay of 25 s is not shorter than the "
        "run (duration = 10 s)"}},
      {"margins_unknown_pass", "margins --pass", "margins " + kRun + " --out OUT --pass sometimes",
       {"error: --pass: expected one of status, decaying, got 'sometimes'"}},
      {"margins_prescan_one", "margins --prescan", "margins " + kRun + " --out OUT --prescan 1",
       {"error: --prescan: expected a whole number from 2 to 100, got '1'"}},
      {"margins_region_unknown_key", "margins --region", "margins " + kRun + " --out OUT --region theta,omega",
       {"error: --region: 'omega' is not an initial-state key; expected two of x, x_dot, theta, theta_dot"}},
      {"margins_region_one_key", "margins --region", "margins " + kRun + " --out OUT --region theta",
       {"error: --region: expected two comma-separated values such as theta,theta_dot, got 'theta'"}},
      {"margins_rays_two", "margins --rays", "margins " + kRun + " --out OUT --region theta,theta_dot --rays 2",
       {"error: --rays: expected a whole number from 3 to 4096, got '2'"}},
      {"margins_region_grid_too_fine", "margins --region-grid", "margins " + kRun + " --out OUT --region x,theta --region-grid 201",
       {"error: --region-grid: expected a whole number from 0 to 200, got '201'"}},
      {"margins_region_extent_not_a_number", "margins --region-extent",
       "margins " + kRun + " --out OUT --region x,theta --region-extent 1,wide", {"error: --region-extent: expected a number, got 'wide'"}},
      // plot
      {"plot_unknown_option", "plot", "plot OUT --dpi 300", {"--dpi"}},
      {"plot_without_run_directory", "plot <run_dir>", "plot", {"error: run_dir: required, not given"}},
      {"plot_run_directory_missing", "plot <run_dir>", "plot no/such/run", {"no/such/run"}},
      {"plot_out_is_a_file", "plot --out", "plot GOOD --out README.md", {"README.md"}},
      {"plot_size_not_a_size", "plot --size", "plot GOOD --out OUT --size big",
       {"--size: expected WIDTHxHEIGHT in pixels", "'big'"}},
      {"plot_size_zero", "plot --size", "plot GOOD --out OUT --size 0x600", {"--size", "0x600"}},
      {"plot_size_absurd", "plot --size", "plot GOOD --out OUT --size 100000x100000",
       {"--size: expected WIDTHxHEIGHT in pixels, 16 to 8192 a side", "'100000x100000'"}},
      {"plot_unknown_format", "plot --format", "plot GOOD --out OUT --format gif", {"error: --format: expected one of png, svg, got 'gif'"}},
      // identify
      {"identify_unknown_option", "identify", "identify --model models/cartpole.urdf --log GOOD --out OUT --fast", {"--fast"}},
      {"identify_without_model", "identify --model", "identify --log GOOD --out OUT", {"error: --model: required, not given"}},
      {"identify_model_missing", "identify --model", "identify --model no/such.urdf --log GOOD --out OUT",
       {"error: no/such.urdf: cannot open URDF file: no such file"}},
      {"identify_without_log", "identify --log", "identify --model models/cartpole.urdf --out OUT", {"error: --log: required, not given"}},
      {"identify_log_missing", "identify --log", "identify --model models/cartpole.urdf --log no/such.csv --out OUT",
       {"error: no/such.csv: cannot open log file: no such file"}},
      {"identify_log_too_short", "identify --log", "identify --model models/cartpole.urdf --log GOOD --out OUT",
       {"/telemetry.csv: too short: 11 samples, the fit needs at least 50"}},
      {"identify_fit_unknown", "identify --fit", "identify --model models/cartpole.urdf --log GOOD --out OUT --fit pole.mas",
       {"error: --fit pole.mas: unknown parameter 'pole.mas' (did you mean 'pole.mass'?)"}},
      {"identify_fit_and_fix", "identify --fit", "identify --model models/cartpole.urdf --log GOOD --out OUT --fit pole.mass --fix pole.mass=0.2",
       {"error: --fit pole.mass: also fixed with --fix pole.mass=...: fit it or fix it"}},
      {"identify_fix_without_value", "identify --fix", "identify --model models/cartpole.urdf --log GOOD --out OUT --fix pole.mass",
       {"error: --fix pole.mass: expected KEY=VALUE, e.g. pole.mass=0.118"}},
      {"identify_fix_negative_mass", "identify --fix", "identify --model models/cartpole.urdf --log GOOD --out OUT --fix pole.mass=-1",
       {"error: --fix pole.mass=-1: pole.mass must be > 0 [kg], got -1"}},
      {"identify_fix_fractional_delay", "identify --fix", "identify --model models/cartpole.urdf --log GOOD --out OUT --fix input.delay=1.5",
       {"error: --fix input.delay=1.5: expected a whole number of physics steps >= 0, got '1.5'"}},
      {"identify_without_out", "identify --out", "identify --model models/cartpole.urdf --log GOOD", {"error: --out: required, not given"}},
      {"identify_out_is_a_file", "identify --out", "identify --model models/cartpole.urdf --log GOOD --out README.md",
       {"error: README.md: cannot create the output directory: it is a file"}},
      {"identify_loss_unknown", "identify --loss", "identify --model models/cartpole.urdf --log GOOD --out OUT --loss l1",
       {"--loss", "l1"}},
      {"identify_loss_scale_without_loss", "identify --loss-scale",
       "identify --model models/cartpole.urdf --log GOOD --out OUT --loss-scale 2",
       {"error: --loss-scale: only with --loss huber or cauchy"}},
      {"identify_loss_scale_zero", "identify --loss-scale",
       "identify --model models/cartpole.urdf --log GOOD --out OUT --loss cauchy --loss-scale 0",
       {"error: --loss-scale: expected a number > 0 (noise units), got 0"}},
      {"identify_segment_zero", "identify --segment", "identify --model models/cartpole.urdf --log GOOD --out OUT --segment 0",
       {"error: --segment: expected a duration > 0 s"}},
      {"identify_max_delay_negative", "identify --max-delay-steps", "identify --model models/cartpole.urdf --log GOOD --out OUT --max-delay-steps -1",
       {"error: --max-delay-steps: expected a whole number from 0 to 1000, got '-1'"}},
      {"identify_max_delay_without_delay_fit", "identify --max-delay-steps", "identify --model models/cartpole.urdf --log GOOD --out OUT --max-delay-steps 3",
       {"error: --max-delay-steps: only with --fit input.delay (the range of the delay search)"}},
      {"identify_gravity_zero", "identify --gravity", "identify --model models/cartpole.urdf --log GOOD --out OUT --gravity 0",
       {"error: --gravity: expected a number > 0"}},
      {"identify_horizon_negative", "identify --horizon", "identify --model models/cartpole.urdf --log GOOD --out OUT --horizon -1",
       {"error: --horizon: expected a duration > 0 s"}},
      {"identify_holdout_missing", "identify --holdout",
       "identify --model models/cartpole.urdf --log tests/data/identify/good_log.csv --out OUT --holdout no/such.csv",
       {"error: --holdout no/such.csv: cannot open log file: no such file"}},
      {"identify_holdout_bad_log", "identify --holdout",
       "identify --model models/cartpole.urdf --log tests/data/identify/good_log.csv --out OUT --holdout tests/data/identify/bad_logs/gap.csv",
       {"error: --holdout tests/data/identify/bad_logs/gap.csv:"}},
      {"identify_holdout_too_short", "identify --holdout",
       "identify --model models/cartpole.urdf --log tests/data/identify/good_log.csv --out OUT --holdout GOOD",
       {"error: --holdout ", "/telemetry.csv: too short: 11 samples, the fit needs at least 50"}},
      {"identify_holdout_shorter_than_the_horizon", "identify --holdout-horizon",
       "identify --model models/cartpole.urdf --log tests/data/identify/good_log.csv --out OUT "
       "--holdout tests/data/identify/held_out_log.csv --holdout-horizon 1",
       {"error: --holdout tests/data/identify/held_out_log.csv: held-out log too short for one prediction window of 1 s (60 samples of "
        "0.01 s; give --holdout-horizon a shorter one)"}},
      {"identify_holdout_also_fitted", "identify --holdout",
       "identify --model models/cartpole.urdf --log tests/data/identify/good_log.csv --out OUT --holdout tests/data/identify/good_log.csv",
       {"error: --holdout tests/data/identify/good_log.csv: also given with --log (a held-out log must not be fitted)"}},
      {"identify_holdout_also_fitted_by_another_name", "identify --holdout",
       "identify --model models/cartpole.urdf --log tests/data/identify/good_log.csv --out OUT --holdout tests/data/identify/bad_logs/../good_log.csv",
       {"error: --holdout tests/data/identify/bad_logs/../good_log.csv: also given with --log (a held-out log must not be fitted)"}},
      {"identify_holdout_horizon_zero", "identify --holdout-horizon",
       "identify --model models/cartpole.urdf --log GOOD --out OUT --holdout GOOD --holdout-horizon 0",
       {"error: --holdout-horizon: expected a duration > 0 s"}},
      {"identify_holdout_horizon_without_holdout", "identify --holdout-horizon",
       "identify --model models/cartpole.urdf --log GOOD --out OUT --holdout-horizon 1",
       {"error: --holdout-horizon: only with --holdout (the window of the held-out check)"}},
      {"identify_design_with_log", "identify --log", "identify --design --model models/cartpole.urdf --log GOOD --out OUT",
       {"error: --log: not with --design (the design writes a scenario; identify its run afterwards with --log)"}},
      {"identify_design_out_is_a_directory", "identify --out", "identify --design --model models/cartpole.urdf --out scenarios",
       {"error: scenarios: is a directory (--design writes a scenario file, e.g. experiment.yaml)"}},
      {"identify_design_model_missing", "identify --model", "identify --design --model no/such.urdf --out OUT",
       {"error: no/such.urdf: cannot open URDF file: no such file"}},
      {"identify_excitation_unknown", "identify --excitation", "identify --design --model models/cartpole.urdf --out OUT --excitation sine",
       {"error: --excitation: expected chirp or prbs, got 'sine'"}},
      {"identify_excitation_without_design", "identify --excitation",
       "identify --model models/cartpole.urdf --log GOOD --out OUT --excitation prbs",
       {"error: --excitation: only with --design (it sets the designed experiment)"}},
      {"identify_theta_bound_zero", "identify --theta-bound", "identify --design --model models/cartpole.urdf --out OUT --theta-bound 0",
       {"error: --theta-bound: expected a bound on |theta| in (0, 0.5] rad, got 0"}},
      {"identify_theta_bound_too_large", "identify --theta-bound", "identify --design --model models/cartpole.urdf --out OUT --theta-bound 2",
       {"error: --theta-bound: expected a bound on |theta| in (0, 0.5] rad, got 2"}},
      {"identify_amplitude_negative", "identify --amplitude", "identify --design --model models/cartpole.urdf --out OUT --amplitude -1",
       {"error: --amplitude: expected a force > 0 N, got -1"}},
      {"identify_amplitude_beyond_the_bound", "identify --amplitude",
       "identify --design --model models/cartpole.urdf --out OUT --amplitude 40 --theta-bound 0.05 --duration 2",
       {"error: --amplitude 40: the designed run on models/cartpole.urdf reaches |theta| = ", "above --theta-bound 0.05 rad; about "}},
      {"identify_duration_zero", "identify --duration", "identify --design --model models/cartpole.urdf --out OUT --duration 0",
       {"error: --duration: expected 1 .. 3600 s, got 0"}},
      {"identify_seed_negative", "identify --seed", "identify --design --model models/cartpole.urdf --out OUT --seed -1",
       {"error: --seed: expected a whole number from 0 to 1000000000, got '-1'"}},
      // render
      {"render_unknown_option", "render", "render OUT --loop", {"--loop"}},
      {"render_without_run_directory", "render <run_dir>", "render", {"error: run_dir: required, not given"}},
      {"render_run_directory_missing", "render <run_dir>", "render no/such/run", {"no/such/run"}},
      {"render_out_in_missing_directory", "render --out", "render GOOD --out no/such/v.mp4",
       {"error: --out no/such/v.mp4: no directory 'no/such' to write it in"}},
      {"render_out_over_the_runs_telemetry", "render --out", "render GOOD --out GOOD/telemetry.csv",
       {"/telemetry.csv: that is the run directory's own telemetry.csv"}},
      {"render_fps_zero", "render --fps", "render GOOD --fps 0", {"video.fps"}},
      {"render_fps_not_a_number", "render --fps", "render GOOD --fps fast", {"error: --fps: expected a number, got 'fast'"}},
      {"render_width_not_a_whole_number", "render --width", "render GOOD --width 64.5",
       {"error: --width: expected a whole number, got '64.5'"}},
      {"render_width_odd", "render --width", "render GOOD --width 641", {"video.width"}},
      {"render_height_too_large", "render --height", "render GOOD --height 100000",
       {"video.height"}},
      {"render_unknown_camera", "render --camera", "render GOOD --camera orbit",
       {"video.camera", "orbit"}},
      {"render_unknown_format", "render --format", "render GOOD --format gif",
       {"video.format", "gif"}},
      {"render_fov_zero", "render --fov", "render GOOD --fov 0", {"video.fov_deg"}},
      {"render_distance_negative", "render --distance", "render GOOD --distance -1",
       {"video.distance"}},
      {"render_crf_out_of_range", "render --crf", "render GOOD --crf 99", {"video.crf"}},
      {"render_unknown_preset", "render --preset", "render GOOD --preset slowest",
       {"video.preset", "slowest"}},
      {"render_threads_zero", "render --threads", "render GOOD --threads 0", {"error: --threads: expected a whole number from 1 to 256, got '0'"}},
      {"render_threads_negative", "render --threads", "render GOOD --threads -2", {"--threads"}},
      {"render_package_path_missing", "render --package-path",
       "render GOOD --package-path no/such/dir", {"no/such/dir"}},
      // report
      {"report_unknown_option", "report", "report OUT --pdf", {"--pdf"}},
      {"report_without_run_directory", "report <run_dir>", "report", {"error: run_dir: required, not given"}},
      {"report_out_over_the_runs_scenario", "report --out", "report GOOD --out GOOD/scenario.yaml",
       {"/scenario.yaml: that is the run directory's own scenario.yaml"}},
      {"report_golden_empty", "report --golden", "report GOOD --golden ''", {"--golden: expected a path, got an empty one"}},
      {"report_golden_missing", "report --golden", "report GOOD --golden no_such.json",
       {"no_such.json"}},
      {"report_out_in_missing_directory", "report --out", "report GOOD --out no/such/r.html",
       {"error: --out no/such/r.html: no directory 'no/such' to write it in"}},
      // campaign
      {"campaign_unknown_option", "campaign", "campaign " + kCampaign + " --out OUT --fast",
       {"error: --fast: not an option of 'cartpole campaign'"}},
      {"campaign_file_with_a_newline", "campaign <campaign>", "campaign \"campaigns/x$(printf '\\nid').yaml\" --out OUT",
       {"error: campaign: expected a path on one line, without control characters; it holds a newline at byte 12 "
        "($'campaigns/x\\nid.yaml')"}},
      {"campaign_without_file", "campaign <campaign>", "campaign --out OUT", {"campaign"}},
      {"campaign_file_is_a_device", "campaign <campaign>", "campaign /dev/zero --out OUT",
       {"error: /dev/zero: cannot open campaign file: not a regular file"}},
      {"campaign_file_missing", "campaign <campaign>", "campaign no_such.yaml --out OUT", {"no_such.yaml"}},
      {"campaign_without_out", "campaign --out", "campaign " + kCampaign, {"error: --out: required, not given"}},
      {"campaign_out_with_a_newline", "campaign --out", "campaign " + kCampaign + " --out \"OUT$(printf '\\nid')\" --slurm --dry-run",
       {"error: --out: expected a path on one line, without control characters; it holds a newline at byte"}},
      {"campaign_out_with_an_escape", "campaign --out", "campaign " + kCampaign + " --out \"OUT$(printf '\\033[2J')\"",
       {"error: --out: expected a path on one line, without control characters; it holds byte 0x1B"}},
      {"campaign_out_with_a_backslash_for_slurm", "campaign --out",
       "campaign " + kCampaign + " --out 'OUT\\x' --slurm --dry-run",
       {"a backslash cannot be written in sbatch's --output (it turns off the %a that names each shard's log)"}},
      {"campaign_set_without_equals", "campaign --set", "campaign " + kCampaign + " --out OUT --set duration",
       {"error: campaigns/mismatch_pole.yaml:7: base: the base scenario with --set: ",
        "paper_case2.yaml: --set duration: expected key.path=value, got no '='"}},
      {"campaign_set_unknown_key", "campaign --set", "campaign " + kCampaign + " --out OUT --set controller.rate_hzz=5",
       {"the base scenario with --set: ", "--set controller.rate_hzz: unknown parameter of controller type 'pct_rbfn' "
        "(did you mean 'rate_hz'?)"}},
      {"campaign_set_a_varied_key", "campaign --set", "campaign " + kCampaign + " --out OUT --set model_overrides.links.pole.mass=0.3",
       {"error: --set model_overrides.links.pole.mass=0.3: the key is axis 'model_overrides.links.pole.mass' "
        "(campaigns/mismatch_pole.yaml:10: vary[0].key), whose values would replace it in every run"}},
      {"campaign_workers_negative", "campaign --workers", "campaign " + kCampaign + " --out OUT --workers -2", {"--workers"}},
      {"campaign_workers_zero", "campaign --workers", "campaign " + kCampaign + " --out OUT --workers 0",
       {"error: --workers: expected a whole number from 1 to 4096, got '0'"}},
      {"campaign_workers_not_a_number", "campaign --workers", "campaign " + kCampaign + " --out OUT --workers many",
       {"error: --workers: expected a whole number from 1 to 4096, got 'many'"}},
      {"campaign_shard_beyond_count", "campaign --shard", "campaign " + kCampaign + " --out OUT --shard 3/2",
       {"--shard: expected K/N with 1 <= K <= N, got '3/2'"}},
      {"campaign_shard_not_k_of_n", "campaign --shard", "campaign " + kCampaign + " --out OUT --shard half",
       {"--shard: expected K/N (e.g. 2/4), got 'half'"}},
      {"campaign_shard_with_slurm", "campaign --shard", "campaign " + kCampaign + " --out OUT --slurm --dry-run --shard 1/2",
       {"error: --shard: not with --slurm (with --slurm the array tasks are the shards: --array N sets their number)"}},
      {"campaign_unknown_keep_telemetry", "campaign --keep-telemetry",
       "campaign " + kCampaign + " --out OUT --keep-telemetry some",
       {"error: --keep-telemetry: expected one of none, failures, all, got 'some' (did you mean 'none'?)"}},
      {"campaign_unknown_isolation", "campaign --isolation", "campaign " + kCampaign + " --out OUT --isolation fork",
       {"error: --isolation: expected one of thread, process, got 'fork'"}},
      {"campaign_array_zero", "campaign --array", "campaign " + kCampaign + " --out OUT --slurm --dry-run --array 0",
       {"error: --array: expected a whole number from 1 to 1000000, got '0'"}},
      {"campaign_array_without_slurm", "campaign --array", "campaign " + kCampaign + " --out OUT --array 8",
       {"error: --array: only with --slurm (it sets the size of the Slurm job array; only --slurm submits jobs)"}},
      {"campaign_partition_empty", "campaign --partition",
       "campaign " + kCampaign + " --out OUT --slurm --dry-run --partition ''",
       {"error: --partition: expected a partition name, got an empty one"}},
      {"campaign_partition_not_a_name", "campaign --partition",
       "campaign " + kCampaign + " --out OUT --slurm --dry-run --partition 'gpu;id'",
       {"error: --partition: expected a partition name (letters, digits, _ - . and , between names), got 'gpu;id'"}},
      {"campaign_partition_without_slurm", "campaign --partition", "campaign " + kCampaign + " --out OUT --partition gpu",
       {"error: --partition: only with --slurm"}},
      {"campaign_time_not_a_duration", "campaign --time", "campaign " + kCampaign + " --out OUT --slurm --dry-run --time soon",
       {"error: --time: expected a Slurm time limit: minutes, MM:SS, HH:MM:SS, D-HH, D-HH:MM or D-HH:MM:SS", "got 'soon'"}},
      {"campaign_time_minutes_past_59", "campaign --time",
       "campaign " + kCampaign + " --out OUT --slurm --dry-run --time 99:99:99",
       {"error: --time: expected a Slurm time limit", "got '99:99:99' (minutes 99 is not below 60)"}},
      {"campaign_time_seconds_past_59", "campaign --time", "campaign " + kCampaign + " --out OUT --slurm --dry-run --time 10:60",
       {"got '10:60' (seconds 60 is not below 60)"}},
      {"campaign_time_hours_past_23_after_days", "campaign --time",
       "campaign " + kCampaign + " --out OUT --slurm --dry-run --time 2-24:00", {"got '2-24:00' (hours 24 is not below 24)"}},
      {"campaign_time_without_slurm", "campaign --time", "campaign " + kCampaign + " --out OUT --time 1:00:00",
       {"error: --time: only with --slurm (the Slurm time limit of each array task"}},
      {"campaign_two_search_axes", "campaign <campaign>",
       "campaign tests/data/campaigns/bad_two_search_axes.yaml --out OUT",
       {"bad_two_search_axes.yaml:6: vary[1].key: axis 'initial_state.theta' is a second search axis"}},
      {"campaign_search_on_a_key_that_is_not_a_number", "campaign <campaign>",
       "campaign tests/data/campaigns/bad_search_key_not_a_number.yaml --out OUT",
       {"search 'plant.engine': expected a key that holds a number, but the base scenario's is 'analytic'"}},
      {"campaign_search_tolerance_beyond_the_bracket", "campaign <campaign>",
       "campaign tests/data/campaigns/bad_search_tolerance_beyond_bracket.yaml --out OUT",
       {"vary[0].search.tolerance: expected a tolerance > 0 and below the bracket's width 1"}},
      {"campaign_dry_run_without_slurm", "campaign", "campaign " + kCampaign + " --out OUT --dry-run",
       {"error: --dry-run: only with --slurm (it writes the Slurm batch scripts without submitting them)"}},
      {"campaign_merge_unknown_option", "campaign merge", "campaign merge --out OUT --force a",
       {"error: --force: not an option of 'cartpole campaign merge'"}},
      {"campaign_merge_without_out", "campaign merge --out", "campaign merge tests/data", {"error: --out: required, not given"}},
      {"campaign_merge_without_shards", "campaign merge <shards>", "campaign merge --out OUT",
       {"error: campaign merge: expected shard directories (SHARD_DIR... or --shard-list FILE), got none"}},
      {"campaign_merge_shard_list_missing", "campaign merge --shard-list", "campaign merge --out OUT --shard-list no_such.txt",
       {"error: no_such.txt: cannot open shard list: no such file"}},
      {"campaign_merge_shard_list_empty", "campaign merge --shard-list", "campaign merge --out OUT --shard-list ''",
       {"error: --shard-list: expected a path, got an empty one"}},
      {"campaign_merge_shard_list_names_no_campaign", "campaign merge --shard-list",
       "campaign merge --out OUT --shard-list tests/data/shard_lists/names_a_directory_without_a_campaign.txt",
       {"error: tests/data: no campaign database (campaign.sqlite) here"}},
      {"campaign_merge_shard_list_with_windows_line_endings", "campaign merge --shard-list",
       "campaign merge --out OUT --shard-list tests/data/shard_lists/windows_line_endings.txt",
       {"error: tests/data/shard_lists/windows_line_endings.txt:1: expected a shard directory on one line; the line "
        "holds a carriage return at byte 11"}},
      {"campaign_merge_shard_not_a_campaign", "campaign merge <shards>", "campaign merge --out OUT tests/data",
       {"tests/data: no campaign database (campaign.sqlite) here"}},
      {"campaign_show_unknown_option", "campaign show", "campaign show tests/data --run 0 --all", {"--all"}},
      {"campaign_show_without_directory", "campaign show <directory>", "campaign show --run 0", {"error: directory: required, not given"}},
      {"campaign_show_not_a_campaign", "campaign show <directory>", "campaign show tests/data --run 0",
       {"tests/data: no campaign database (campaign.sqlite) here"}},
      {"campaign_show_run_not_a_number", "campaign show --run", "campaign show tests/data --run first",
       {"error: --run: expected a whole number, got 'first'"}},
      {"campaign_report_unknown_option", "campaign report", "campaign report tests/data --pdf", {"--pdf"}},
      {"campaign_report_without_directory", "campaign report <directory>", "campaign report", {"error: directory: required, not given"}},
      {"campaign_report_not_a_campaign", "campaign report <directory>", "campaign report tests/data",
       {"tests/data: no campaign database (campaign.sqlite) here"}},
      {"campaign_report_out_in_missing_directory", "campaign report --out", "campaign report tests/data --out no/such/r.html",
       {"tests/data: no campaign database"}},
      {"campaign_report_worst_negative", "campaign report --worst", "campaign report tests/data --worst -1",
       {"error: --worst: expected a whole number 0 or more, got '-1'"}},
      {"campaign_report_threads_zero", "campaign report --threads", "campaign report tests/data --threads 0",
       {"error: --threads: expected a whole number from 1 to 256, got '0'"}},
      // A global option (on the root; every subcommand takes it).
      {"error_format_unknown", "--error-format", "run " + kRun + " --out OUT --error-format xml",
       {"error: --error-format: expected one of text, json, got 'xml'"}}};
  return catalogue;
}

INSTANTIATE_TEST_SUITE_P(Catalogue, BadCommandLineTest, ::testing::ValuesIn(bad_command_lines()),
                         [](const ::testing::TestParamInfo<BadCommandLine>& param) { return param.param.name; });

// Not bad input: Linux paths may be any bytes. The run directory is complete, its JSON valid,
// with U+FFFD where the path's bytes are not UTF-8.
TEST(CommandLinePaths, ThatAreNotUtf8StillGiveACompleteRunDirectory) {
  const fs::path scratch = fs::path(::testing::TempDir()) / ("latin1_paths_" + std::to_string(::getpid()));
  fs::remove_all(scratch);
  fs::create_directories(scratch);
  const fs::path scenario = scratch / "caf\xE9.yaml";
  fs::copy_file("tests/data/scenarios/collected_model_lqr.yaml", scenario);
  const fs::path out = scratch / "out\xFF";
  const testing::CommandResult r = testing::run_cartpole(
      "run '" + scenario.string() + "' --out '" + out.string() +
      "' --quiet --set duration=0.01 --set model=" + fs::absolute("models/cartpole.urdf").string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  for (const char* file : {"telemetry.csv", "metrics.json", "run.json", "scenario.yaml"}) {
    EXPECT_TRUE(fs::is_regular_file(out / file)) << file;
  }
  std::ifstream run_json(out / "run.json");
  const std::string text((std::istreambuf_iterator<char>(run_json)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("caf\xEF\xBF\xBD.yaml"), std::string::npos) << text.substr(0, 600);  // U+FFFD
  fs::remove_all(scratch);
}

// What the parser offers: the global options ("--error-format"), each subcommand ("campaign
// merge"), and each of its options and positional arguments that takes a value ("run --out",
// "run <scenario>").
void collect_options(const CLI::App& app, const std::string& path, std::set<std::string>& out) {
  for (const CLI::Option* option : app.get_options()) {
    if (option->get_items_expected_max() == 0) continue;  // a flag
    const std::string name = option->get_lnames().empty() ? "<" + option->get_name() + ">" : "--" + option->get_lnames().front();
    out.insert(path.empty() ? name : path + " " + name);
  }
}

void collect(const CLI::App& app, const std::string& path, std::set<std::string>& out) {
  if (path.empty()) collect_options(app, path, out);  // the global options ("--error-format")
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
    const std::string sub_path = (path.empty() ? "" : path + " ") + sub->get_name();
    out.insert(sub_path);
    collect_options(*sub, sub_path, out);
    collect(*sub, sub_path, out);
  }
}

TEST(BadCommandLineCatalogue, EverySubcommandAndOptionHasACase) {
  CLI::App app;
  add_all_commands(app);
  std::set<std::string> offered;
  collect(app, "", offered);
  ASSERT_GT(offered.size(), 40u);
  std::set<std::string> covered;
  for (const BadCommandLine& c : bad_command_lines()) covered.insert(c.covers);
  for (const std::string& item : offered) EXPECT_EQ(covered.count(item), 1u) << "no bad command line for '" << item << "'";
  for (const std::string& item : covered) {
    EXPECT_TRUE(item.empty() || offered.count(item) == 1) << "'" << item << "' is not in the parser";
  }
}

}  // namespace
}  // namespace cartpole
