// The catalogue of bad scenarios: each file under tests/data/scenarios/ is named after its defect;
// `cartpole run` must exit 1 with a message that names the file, the key and what was wrong.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "tests/support/cartpole_command.h"

namespace cartpole {
namespace {

struct BadScenario {
  std::string file;
  std::vector<std::string> message_parts;  // each must appear in stderr
};
void PrintTo(const BadScenario& c, std::ostream* os) { *os << c.file; }

using testing::CommandResult;
using testing::run_cartpole;

class BadScenarioTest : public ::testing::TestWithParam<BadScenario> {};

TEST_P(BadScenarioTest, ExitsWithAClearMessage) {
  const BadScenario& c = GetParam();
  const std::string path = "tests/data/scenarios/" + c.file;
  const std::string out_dir = ::testing::TempDir() + "bad_scenario_" + c.file;
  const CommandResult r = run_cartpole("run " + path + " --out " + out_dir + " --quiet");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("error: " + path), std::string::npos) << r.output;
  for (const std::string& part : c.message_parts) {
    EXPECT_NE(r.output.find(part), std::string::npos) << "missing '" << part << "' in: " << r.output;
  }
  EXPECT_EQ(r.output.find("terminate called"), std::string::npos) << r.output;
}

const std::vector<BadScenario>& bad_scenarios() {
  static const std::vector<BadScenario> catalogue = {
        BadScenario{"unknown_top_level_key.yaml", {":5: controler: unknown key", "did you mean 'controller'"}},
        BadScenario{"unknown_nested_key.yaml", {":4: controller.rate_hzz", "did you mean 'rate_hz'"}},
        BadScenario{"unknown_controller_type.yaml", {"controller.type", "got 'pct_rbf'", "did you mean 'pct_rbfn'"}},
        BadScenario{"duration_not_a_number.yaml", {":2: duration", "expected a positive number [s]", "got 'abc'"}},
        BadScenario{"negative_dt.yaml", {"plant.dt", "expected a positive number [s]", "got '-0.001'"}},
        BadScenario{"zero_dt.yaml", {"plant.dt", "expected a positive number", "got '0'"}},
        BadScenario{"control_period_not_multiple.yaml", {"controller.rate_hz", "whole multiple", "plant.dt = 0.001 s"}},
        BadScenario{"missing_model_file.yaml", {"model: model file not found", "no_such_model.urdf"}},
        BadScenario{"missing_duration.yaml", {"duration: required", "got nothing"}},
        BadScenario{"missing_seed.yaml", {"seed: required", "integer"}},
        BadScenario{"malformed_yaml.yaml", {"malformed YAML"}},
        BadScenario{"unknown_engine.yaml", {"plant.engine", "bullet | analytic", "did you mean 'bullet'"}},
        BadScenario{"unknown_disturbance_kind.yaml", {"disturbances[0].kind", "did you mean 'pole_torque'"}},
        BadScenario{"model_path_component_too_long.yaml", {":5: model: cannot look up", "File name too long"}},
        BadScenario{"alias_inside_itself.yaml",
                    {":6: initial_state.x.x.x", "nested more than 64 levels deep (an alias inside the node it names?)"}},
        BadScenario{"second_yaml_document.yaml",
                    {":7: a second YAML document (after '---'): a scenario file holds one, and the rest would be ignored"}},
        BadScenario{"comma_at_the_start_of_a_line.yaml",
                    {"comma_at_the_start_of_a_line.yaml: malformed YAML: the parser makes no progress"}},
        BadScenario{"initial_angle_beyond_fall_angle.yaml",
                    {":3: initial_state.theta: 2 rad is beyond termination.fall_angle = 1.5 rad",
                     "would end 'fell' at t = 0"}},
        BadScenario{"initial_position_off_the_track.yaml",
                    {":3: initial_state.x: 1.5 m is off the track: the cart joint 'cart_slide' allows -1 to 1 m",
                     "would end 'track_limit' at t = 0"}},
        BadScenario{"initial_angle_outside_pole_joint_limits.yaml",
                    {":3: initial_state.theta: 1.6 rad is the joint angle 1.6 rad, outside the joint's limits: the "
                     "pole joint 'pendulum_hinge' allows joint angles -1.5 to 1.5 rad"}},
        BadScenario{"fall_angle_reaches_pole_stops_on_analytic.yaml",
                    {":5: termination.fall_angle: with fall_angle = 2 rad the pole can reach its stops",
                     "which the analytic engine does not enforce"}},
        BadScenario{"window_between_two_steps.yaml",
                    {":7: disturbances[0].windows[0]: the window [0.0105, 0.0108]: 0.0105 s is not a whole number of "
                     "physics steps of plant.dt = 0.001 s", "so it would never act: use 0.01 or 0.011 s"}},
        BadScenario{"window_edge_between_steps.yaml",
                    {":7: disturbances[0].windows[0]: the window [0.02, 0.0305]: 0.0305 s is not a whole number",
                     "so it would act over [0.02, 0.031): use 0.03 or 0.031 s"}},
        BadScenario{"windows_overlapping.yaml",
                    {":7: disturbances[0].windows[1]: the window [0.02, 0.04] overlaps windows[0] [0.01, 0.03]"}},
        BadScenario{"pulse_width_not_whole_steps.yaml",
                    {":7: disturbances[0].pulse_train: width = 0.0015 s is not a whole number of physics steps of "
                     "plant.dt = 0.001 s", "use 0.001 or 0.002 s"}},
        BadScenario{"name_not_utf8.yaml", {"name_not_utf8.yaml: scenario file is not UTF-8 text: line 5, column 13 (byte 0xE9)"}},
        BadScenario{"disturbance_label_with_comma.yaml",
                    {":6: disturbances[0].label", "expected letters, digits", "got 'push, big'"}},
        BadScenario{"disturbance_label_used_twice.yaml",
                    {":7: disturbances[1].label", "'push' is already the label of disturbances[0]"}},
        BadScenario{"controller_field_out_of_range.yaml", {":6: controller.cart_mass", ">= 0 [kg]", "got -1"}},
        BadScenario{"controller_setting_its_law_does_not_read.yaml",
                    {":7: controller.epsilon: applies only to robust_term tanh or sat, and robust_term is sign"}},
        BadScenario{"encoder_counts_and_resolution_disagree.yaml",
                    {":6: sensors.theta.resolution: 0.01 rad disagrees with counts_per_revolution",
                     "give one of the two"}},
        BadScenario{"parameter_of_another_controller_type.yaml",
                    {":6: controller.r1", "unknown parameter of controller type 'lqr'", "known: type, rate_hz"}},
        BadScenario{"window_end_before_start.yaml", {"disturbances[0].windows[0]", "start < end", "[2.0, 1.0]"}},
        BadScenario{"disturbance_without_schedule.yaml", {"disturbances[0]", "exactly one schedule", "got 0"}},
        BadScenario{"unknown_disturbance_link.yaml", {"disturbances[0].link", "'polee'", "did you mean 'pole'"}},
        BadScenario{"point_not_three_numbers.yaml", {"disturbances[0].point", "3 numbers", "got 2 entries"}},
        BadScenario{"unknown_controller_parameter.yaml", {"controller.k4", "unknown parameter", "k1"}},
        BadScenario{"invalid_controller_parameter.yaml", {"controller.ghat_min", "> 0", "got -1"}},
        BadScenario{"negative_noise.yaml", {"sensors.theta.noise_std", "non-negative", "got '-0.1'"}},
        BadScenario{"unknown_velocity_source.yaml", {"sensors.theta_dot.source", "measured | finite_difference"}},
        BadScenario{"noise_on_finite_difference_velocity.yaml",
                    {"sensors.theta_dot.noise_std", "applies only to source: measured"}},
        BadScenario{"not_a_mapping.yaml", {"expected a mapping of scenario keys", "a sequence"}},
        BadScenario{"duplicate_key.yaml", {":4: duration: duplicate key 'duration' (first at line 2)"}},
        BadScenario{"duplicate_nested_key.yaml", {":7: controller.rate_hz: duplicate key 'rate_hz' (first at line 6)"}},
        BadScenario{"duplicate_key_in_list_entry.yaml",
                    {":6: disturbances[0].torque: duplicate key 'torque' (first at line 6)"}},
        BadScenario{"duration_infinite.yaml", {":2: duration", "expected a finite positive number [s]", "got '.inf'"}},
        BadScenario{"duration_exceeds_step_bound.yaml",
                    {":2: duration", "1000000000000 physics steps, more than the 1000000000 a run may take"}},
        BadScenario{"dt_below_a_nanosecond.yaml", {":2: plant.dt: expected a physics step from 1e-09 to 1 s, got 1e-10"}},
        BadScenario{"dt_too_small_for_step_bound.yaml",
                    {":3: duration", "plant.dt = 1e-08 s", "2000000000 physics steps, more than the 1000000000"}},
        BadScenario{"force_on_fixed_base_link.yaml",
                    {":6: disturbances[0].link", "link 'rail' is the fixed base of", "a force on it would be ignored",
                     "push the cart ('cart'), the pole ('pole')"}},
        BadScenario{"held_tape_exceeds_memory_bound.yaml",
                    {":2: duration", "86400000 physics steps", "bytes per step", "8 GiB bound on a run's tape in memory",
                     "(outputs.streaming: never)"}},
        BadScenario{"dt_longer_than_run.yaml",
                    {":2: plant.dt", "physics step 0.5 s is longer than the run (duration = 0.1 s)"}},
        BadScenario{"sensor_delay_longer_than_run.yaml",
                    {":5: sensors.theta.delay", "1e+09 s is not shorter than the run (duration = 0.1 s)"}},
        BadScenario{"sensor_bias_infinite.yaml", {":5: sensors.x.bias", "expected a finite number [m]", "got '.inf'"}},
        BadScenario{"sensor_noise_beyond_full_scale.yaml",
                    {":5: sensors.theta.noise_std: expected 0 to 6.283185307179586 [rad] (the channel's full scale is "
                     "one revolution, 2π rad), got 1e+308"}},
        BadScenario{"sensor_rate_above_physics_rate.yaml",
                    {":5: sensors.x.rate_hz: expected 0 to 1000 [Hz] (a channel samples at most once per physics step "
                     "of plant.dt = 0.001 s), got 5000"}},
        BadScenario{"sensor_filter_time_constant_too_long.yaml",
                    {":5: sensors.x_dot.filter_time_constant: expected 0 to 10 [s]", "got 1e+300"}},
        BadScenario{"encoder_counts_above_bound.yaml",
                    {":5: sensors.theta.counts_per_revolution", "from 1 to 4294967296", "got '100000000000'"}},
        BadScenario{"outer_loop_position_gain_unstable.yaml",
                    {":8: controller.outer_kx: L * outer_kx = 1.33", "must be < 1: with L = J_pivot/(m l) = 0.667",
                     "the outer loop is unstable (docs/controller-extensions.md"}},
        BadScenario{"outer_loop_filter_faster_than_lever.yaml",
                    {":9: controller.outer_filter_time_constant: must exceed L * outer_kv = 0.2", "s: with L = "
                     "J_pivot/(m l) = 0.667", "(got 0.1 s)"}},
        BadScenario{"telemetry_decimation_above_int.yaml",
                    {":5: outputs.telemetry_decimation", "from 1 to 2147483647", "got '4294967297'"}},
        BadScenario{"video_width_above_bound.yaml", {":5: outputs.video.width", "from 1 to 2147483647", "got '4294967296'"}},
        BadScenario{"video_height_above_bound.yaml", {":5: outputs.video.height", "from 1 to 2147483647", "got '2147483648'"}},
        BadScenario{"video_crf_above_bound.yaml", {":5: outputs.video.crf", "from 0 to 51", "got '60'"}},
        // Checked although these runs make no video: `render` would refuse their scenario.yaml.
        BadScenario{"video_fps_above_bound.yaml",
                    {":5: outputs.video.fps: expected 1 to 240 frames per second of sim time, got 1000"}},
        BadScenario{"video_fps_below_one.yaml", {":5: outputs.video.fps: expected 1 to 240", "got 1e-300"}},
        BadScenario{"video_preset_unknown.yaml", {":5: outputs.video.preset: expected one of ultrafast", "got 'warp'"}},
        BadScenario{"window_after_end_of_run.yaml",
                    {":6: disturbances[0].windows[1]", "[2, 3] starts at 2 s", "after the end of the run (duration = 1 s)"}},
        BadScenario{"pulse_train_after_end_of_run.yaml",
                    {":6: disturbances[0].pulse_train", "first pulse starts at 5 s", "after the end of the run"}},
        BadScenario{"pulse_train_period_below_step.yaml",
                    {":6: disturbances[0].pulse_train", "1000000000000 pulses", "more than the run's 1000 physics steps"}},
        BadScenario{"pulse_train_count_above_steps.yaml",
                    {":6: disturbances[0].pulse_train", "4294967297 pulses", "more than the run's 1000 physics steps"}},
        BadScenario{"alias_expansion_bomb.yaml", {"expands to more than 1000000 nodes (anchors and aliases?)"}},
        BadScenario{"impulse_after_end_of_run.yaml",
                    {":6: disturbances[0].time", "delivered at 1 s", "after the end of the run (duration = 1 s)"}},
        BadScenario{"package_path_not_a_directory.yaml",
                    {":2: package_paths", "'no_such_directory' is not a directory (looked for ", "tests/data/scenarios/no_such_directory)"}},
        BadScenario{"package_paths_a_mapping.yaml",
                    {":2: package_paths", "expected a directory or a list of directories, got a mapping"}},
        BadScenario{"sensor_delay_not_whole_steps.yaml",
                    {":5: sensors.theta.delay", "0.0025 s is not a whole number of physics steps of plant.dt = 0.001 s",
                     "(2.5 steps): use 0.002 or 0.003 s"}},
        BadScenario{"duration_not_whole_steps.yaml",
                    {":2: duration", "duration = 0.0105 s is not a whole number of physics steps", "use 0.01 or 0.011 s"}}};
  return catalogue;
}

// Fixtures under tests/data/scenarios/ that are good inputs for other tests, not bad ones.
const std::vector<std::string> kGoodFixtures = {"collected_model_lqr.yaml", "mesh_visuals_in_a_package.yaml",
                                                "mesh_visuals_with_package_paths.yaml"};

INSTANTIATE_TEST_SUITE_P(
    Catalogue, BadScenarioTest,
    ::testing::ValuesIn(bad_scenarios()),
    [](const ::testing::TestParamInfo<BadScenario>& param) {
      return param.param.file.substr(0, param.param.file.size() - 5);
    });

// Every file of the catalogue's directory is in the catalogue (or a named good fixture), so a bad
// input cannot be added without the test of its message.
TEST(BadScenarioCatalogue, EveryFileHasItsTest) {
  for (const auto& entry : std::filesystem::directory_iterator("tests/data/scenarios")) {
    const std::string name = entry.path().filename().string();
    const bool listed = std::any_of(bad_scenarios().begin(), bad_scenarios().end(),
                                    [&](const BadScenario& c) { return c.file == name; }) ||
                        std::find(kGoodFixtures.begin(), kGoodFixtures.end(), name) != kGoodFixtures.end();
    EXPECT_TRUE(listed) << "tests/data/scenarios/" << name << " has no entry in the catalogue";
  }
  for (const BadScenario& c : bad_scenarios()) {
    EXPECT_TRUE(std::filesystem::exists("tests/data/scenarios/" + c.file)) << c.file;
  }
}

// The catalogue of bad --set overrides, each applied to a good scenario: exit 1 with a message that
// names the override as given ("--set <text>") and what is wrong with it, never a crash.
struct BadOverride {
  std::string name;  // of the test case: the defect
  std::string scenario;
  std::string assignment;  // passed as one argument, single-quoted
  std::vector<std::string> message_parts;
};
void PrintTo(const BadOverride& c, std::ostream* os) { *os << c.assignment; }

class BadOverrideTest : public ::testing::TestWithParam<BadOverride> {};

TEST_P(BadOverrideTest, ExitsWithAClearMessage) {
  const BadOverride& c = GetParam();
  const std::string out_dir = ::testing::TempDir() + "bad_override_" + c.name;
  const CommandResult r =
      run_cartpole("run " + c.scenario + " --out " + out_dir + " --quiet --set '" + c.assignment + "'");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("error: " + c.scenario + ": --set "), std::string::npos) << r.output;
  for (const std::string& part : c.message_parts) {
    EXPECT_NE(r.output.find(part), std::string::npos) << "missing '" << part << "' in: " << r.output;
  }
  EXPECT_EQ(r.output.find("terminate called"), std::string::npos) << r.output;
  EXPECT_NE(std::system(("test -e " + out_dir).c_str()), 0) << "a bad override must not create " << out_dir;
}

const std::string kNoDisturbances = "scenarios/paper_case1.yaml";
const std::string kOneDisturbance = "scenarios/paper_case2.yaml";

INSTANTIATE_TEST_SUITE_P(
    Catalogue, BadOverrideTest,
    ::testing::Values(
        BadOverride{"index_not_a_number", kOneDisturbance, "disturbances[x].phi=1",
                    {"--set disturbances[x].phi=1: index [x] is not a whole number >= 0"}},
        BadOverride{"index_negative", kOneDisturbance, "disturbances[-1].phi=1",
                    {"--set disturbances[-1].phi=1: index [-1] is not a whole number >= 0"}},
        BadOverride{"empty_index", kOneDisturbance, "disturbances[].phi=1",
                    {"--set disturbances[].phi=1: empty index []"}},
        BadOverride{"index_of_20_digits", kOneDisturbance, "disturbances[99999999999999999999].phi=1",
                    {"--set disturbances[99999999999999999999].phi=1: there is no entry [99999999999999999999]",
                     "disturbances has 1 entry"}},
        BadOverride{"index_past_the_end", kOneDisturbance, "disturbances[1].phi=1",
                    {"--set disturbances[1].phi=1: there is no entry [1] to set: disturbances has 1 entry"}},
        BadOverride{"index_into_an_absent_list", kNoDisturbances, "disturbances[0].phi=1",
                    {"--set disturbances[0].phi=1: there is no entry [0] to set: disturbances is not in the scenario"}},
        BadOverride{"unclosed_bracket", kOneDisturbance, "disturbances[0.phi=1", {"'[' without a closing ']'"}},
        BadOverride{"stray_closing_bracket", kOneDisturbance, "disturbances]0.phi=1", {"']' without an opening '['"}},
        BadOverride{"key_glued_to_index", kOneDisturbance, "disturbances[0]phi=1",
                    {"expected '.' or '[' after 'disturbances[0]'"}},
        BadOverride{"only_a_dot", kNoDisturbances, ".=1", {"--set .=1: empty key name in the key path"}},
        BadOverride{"empty_part_between_dots", kNoDisturbances, "a..b=1", {"--set a..b=1: empty key name"}},
        BadOverride{"trailing_dot", kNoDisturbances, "plant.=1", {"--set plant.=1: empty key name"}},
        BadOverride{"empty_key", kNoDisturbances, "=1", {"--set =1: expected key.path=value, got an empty key path"}},
        BadOverride{"no_equals_sign", kNoDisturbances, "duration", {"--set duration: expected key.path=value"}},
        BadOverride{"index_at_the_top", kNoDisturbances, "[0]=1",
                    {"--set [0]=1: the key path starts with an index; the top level is a mapping of keys"}},
        BadOverride{"index_on_a_mapping", kNoDisturbances, "controller[0]=1",
                    {"--set controller[0]=1: controller is a mapping of keys, not a list: [0] cannot select an entry"}},
        BadOverride{"index_on_a_nested_mapping", kNoDisturbances, "plant[0].dt=1",
                    {"--set plant[0].dt=1: plant is a mapping of keys, not a list"}},
        BadOverride{"key_on_a_list", kOneDisturbance, "disturbances.phi=1",
                    {"--set disturbances.phi=1: disturbances is a list: select an entry by index, e.g. "
                     "disturbances[0].phi"}},
        BadOverride{"key_on_a_list_inside", kOneDisturbance, "disturbances[0].windows.start=1",
                    {"disturbances[0].windows is a list: select an entry by index"}},
        BadOverride{"key_inside_a_value", kNoDisturbances, "duration.x=1",
                    {"--set duration.x=1: duration is a value ('20.0'), not a mapping: 'x' cannot be set inside it"}},
        BadOverride{"index_on_a_value", kNoDisturbances, "duration[0]=1",
                    {"--set duration[0]=1: duration is a value ('20.0'), not a list"}},
        BadOverride{"alias_inside_itself", kNoDisturbances, "initial_state=&a {theta: *a}",
                    {"--set initial_state=&a {theta: *a}:1: theta.theta", "nested more than 64 levels deep"}},
        BadOverride{"value_not_utf8", kNoDisturbances, "name=caf\xE9", {"--set name=caf", ": not UTF-8 text: byte 9 of the override"}},
        BadOverride{"empty_value", kNoDisturbances, "controller.k1=",
                    {"--set controller.k1=: expected key.path=value, got an empty value",
                     "for an empty string write controller.k1=\"\""}},
        BadOverride{"blank_value", kNoDisturbances, "duration=  ", {"--set duration=  : ", "got an empty value"}},
        BadOverride{"duplicate_key_in_the_value", kNoDisturbances, "initial_state={x: 0, x: 1}",
                    {"--set initial_state={x: 0, x: 1}: duplicate key 'x' in the value"}},
        BadOverride{"infinite_duration", kNoDisturbances, "duration=.inf",
                    {"--set duration: expected a finite positive number [s], got '.inf'"}},
        BadOverride{"duration_beyond_the_step_bound", kNoDisturbances, "duration=1e9",
                    {"--set duration: ", "1000000000000 physics steps, more than the 1000000000 a run may take"}},
        BadOverride{"dt_beyond_the_step_bound", kNoDisturbances, "plant.dt=1e-8",
                    {"--set plant.dt: duration = 20 s at plant.dt = 1e-08 s is 2000000000 physics steps",
                     "more than the 1000000000"}},
        BadOverride{"dt_longer_than_a_second", kNoDisturbances, "plant.dt=30",
                    {"--set plant.dt: expected a physics step from 1e-09 to 1 s, got 30"}},
        BadOverride{"sensor_delay_of_1e9_s", kNoDisturbances, "sensors.x.delay=1e9",
                    {"--set sensors.x.delay: a delay of 1e+09 s is not shorter than the run"}},
        BadOverride{"decimation_above_int", kNoDisturbances, "outputs.telemetry_decimation=2147483648",
                    {"--set outputs.telemetry_decimation: expected an integer from 1 to 2147483647"}},
        BadOverride{"video_width_above_bound", kNoDisturbances, "outputs.video.width=2147483648",
                    {"--set outputs.video.width: expected an integer from 1 to 2147483647, got '2147483648'"}},
        BadOverride{"bad_field_inside_a_whole_list", kNoDisturbances,
                    "disturbances=[{kind: pole_torque, torque: x, windows: [[0, 0.1]]}]",
                    {"--set disturbances: disturbances[0].torque: expected a number [N*m], got 'x'"}},
        BadOverride{"integer_with_a_leading_zero", kNoDisturbances, "seed=010",
                    {"--set seed: expected an integer >= 0 in decimal, got '010'",
                     "a leading zero is octal in YAML 1.1 and decimal in YAML 1.2"}},
        BadOverride{"integer_in_hexadecimal", kNoDisturbances, "outputs.telemetry_decimation=0x10",
                    {"--set outputs.telemetry_decimation: expected an integer from 1 to 2147483647 in decimal, "
                     "got '0x10'"}},
        BadOverride{"integer_beyond_64_bits", kNoDisturbances, "seed=99999999999999999999",
                    {"--set seed: expected an integer >= 0, got '99999999999999999999' (beyond a 64-bit integer)"}},
        BadOverride{"integer_written_as_a_fraction", kNoDisturbances, "seed=1.5",
                    {"--set seed: expected an integer >= 0, got '1.5'"}}),
    [](const ::testing::TestParamInfo<BadOverride>& param) { return param.param.name; });

TEST(RunCommand, ShorteningARunOnTheCommandLineCutsItsSchedule) {
  // paper_case2's second window starts at 12.5 s: past the end of a 0.01 s run, which is what
  // --set duration asks for, so it is not an error there (in the file it would be).
  const std::string out = ::testing::TempDir() + "shortened_run";
  std::filesystem::remove_all(out);
  const CommandResult r =
      run_cartpole("run scenarios/paper_case2_analytic.yaml --out " + out + " --quiet --set duration=0.01");
  EXPECT_EQ(r.exit_code, 0) << r.output;
}

TEST(RunCommand, MissingScenarioFileIsAnError) {
  const CommandResult r = run_cartpole("run tests/data/scenarios/does_not_exist.yaml --out " +
                                       ::testing::TempDir() + "missing --quiet");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("does_not_exist.yaml: cannot open scenario file"), std::string::npos) << r.output;
}

TEST(RunCommand, BadSetOverrideNamesTheKey) {
  const CommandResult r = run_cartpole("run scenarios/paper_case1_analytic.yaml --out " + ::testing::TempDir() +
                                       "override --quiet --set controller.ghat_mni=2");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("--set controller.ghat_mni"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("did you mean 'ghat_min'"), std::string::npos) << r.output;
}

TEST(RunCommand, NoOutputIsWrittenForABadScenario) {
  const std::string out = ::testing::TempDir() + "never_written";
  run_cartpole("run tests/data/scenarios/negative_dt.yaml --out " + out + " --quiet");
  EXPECT_NE(std::system(("test -e " + out).c_str()), 0) << "a bad scenario must not create " << out;
}

}  // namespace
}  // namespace cartpole
