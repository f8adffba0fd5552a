// The catalogue of bad scenarios: each file under tests/data/scenarios/ is named after its defect;
// `cartpole run` must exit 1 with a message that names the file, the key and what was wrong.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <string>
#include <sys/wait.h>

namespace cartpole {
namespace {

struct BadScenario {
  std::string file;
  std::vector<std::string> message_parts;  // each must appear in stderr
};
void PrintTo(const BadScenario& c, std::ostream* os) { *os << c.file; }

struct CommandResult {
  int exit_code = -1;
  std::string output;
};

CommandResult run_cartpole(const std::string& arguments) {
  const std::string command = std::string(CARTPOLE_BINARY) + " " + arguments + " 2>&1";
  CommandResult result;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return result;
  std::array<char, 4096> buffer{};
  size_t n = 0;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) result.output.append(buffer.data(), n);
  const int status = pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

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

INSTANTIATE_TEST_SUITE_P(
    Catalogue, BadScenarioTest,
    ::testing::Values(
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
        BadScenario{"not_a_mapping.yaml", {"expected a mapping of scenario keys", "a sequence"}}),
    [](const ::testing::TestParamInfo<BadScenario>& param) {
      return param.param.file.substr(0, param.param.file.size() - 5);
    });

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
