// --error-format json: one JSON object a line with the error's parts; the text form unchanged.
#include "src/app/error_output.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "tests/support/cartpole_command.h"

namespace cartpole {
namespace {

using nlohmann::json;

TEST(ErrorJson, HasEachFieldTheErrorKnows) {
  const Error e(SourceLocation{"s.yaml", 4, 9, "controller.rate", ""}, "unknown key", "did you mean 'rate_hz'?",
                "; known keys here: type, rate_hz");
  const json j = json::parse(error_json(e));
  EXPECT_EQ(j.at("severity"), "error");
  EXPECT_EQ(j.at("message"), e.what());
  EXPECT_EQ(j.at("file"), "s.yaml");
  EXPECT_EQ(j.at("line"), 4);
  EXPECT_EQ(j.at("column"), 9);
  EXPECT_EQ(j.at("key"), "controller.rate");
  EXPECT_EQ(j.at("hint"), "did you mean 'rate_hz'?");
  EXPECT_EQ(error_json(e).find('\n'), std::string::npos);
}

TEST(ErrorJson, LeavesOutWhatTheErrorDoesNotKnow) {
  const json plain = json::parse(error_json(Error("out of memory")));
  EXPECT_EQ(plain, (json{{"severity", "error"}, {"message", "out of memory"}}));
  const json option = json::parse(error_json(Error(SourceLocation{"", 0, 0, "--workers", ""}, "expected a whole number, got 'x'")));
  EXPECT_EQ(option, (json{{"severity", "error"}, {"message", "--workers: expected a whole number, got 'x'"}, {"key", "--workers"}}));
}

TEST(ErrorJson, BytesThatAreNotUtf8BecomeReplacementCharacters) {
  const json j = json::parse(error_json(Error(SourceLocation{"caf\xE9.yaml", 1, 0, "", ""}, "bad")));
  EXPECT_EQ(j.at("file"), "caf\xEF\xBF\xBD.yaml");
}

TEST(PrintError, TextIsTheMessageAfterError) {
  std::ostringstream out;
  print_error(out, ErrorFormat::text, Error(SourceLocation{"s.yaml", 2, 0, "seed", ""}, "required"));
  EXPECT_EQ(out.str(), "error: s.yaml:2: seed: required\n");
}

TEST(ErrorFormatIn, ReadsTheOptionBeforeParsing) {
  const auto format_of = [](std::vector<const char*> argv) {
    argv.insert(argv.begin(), "cartpole");
    return error_format_in(static_cast<int>(argv.size()), argv.data());
  };
  EXPECT_EQ(format_of({"run", "x.yaml"}), ErrorFormat::text);
  EXPECT_EQ(format_of({"run", "x.yaml", "--error-format", "json"}), ErrorFormat::json);
  EXPECT_EQ(format_of({"--error-format=json", "run"}), ErrorFormat::json);
  EXPECT_EQ(format_of({"run", "--error-format", "text"}), ErrorFormat::text);
  EXPECT_EQ(format_of({"run", "--", "--error-format", "json"}), ErrorFormat::text);
}

// The tool's stderr with --error-format json: exactly one JSON object, exit 1.
json json_error_of(const std::string& arguments) {
  const testing::CommandResult r = testing::run_cartpole(arguments + " --error-format json");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_FALSE(r.output.empty());
  EXPECT_EQ(r.output.find('\n'), r.output.size() - 1) << "one line: " << r.output;
  try {
    return json::parse(r.output);
  } catch (const json::exception& e) {
    ADD_FAILURE() << "not JSON: " << r.output;
    return json();
  }
}

TEST(ErrorFormatJson, ABadScenarioNamesItsFileLineAndKey) {
  const json j = json_error_of("run tests/data/scenarios/invalid_controller_parameter.yaml --out /nonexistent/run");
  EXPECT_EQ(j.value("file", ""), "tests/data/scenarios/invalid_controller_parameter.yaml");
  EXPECT_EQ(j.value("line", 0), 4);
  EXPECT_EQ(j.value("key", ""), "controller.ghat_min");
  EXPECT_EQ(j.value("message", ""),
            "tests/data/scenarios/invalid_controller_parameter.yaml:4: controller.ghat_min: must be finite and > 0 "
            "[N^-1 rad/s^2] (got -1)");
}

TEST(ErrorFormatJson, ABadCampaignAxisNamesItsFileLineAndKey) {
  const json j = json_error_of("campaign tests/data/campaigns/bad_draws_without_samples.yaml --out /nonexistent/campaign");
  EXPECT_EQ(j.value("file", ""), "tests/data/campaigns/bad_draws_without_samples.yaml");
  EXPECT_EQ(j.value("line", 0), 4);
  EXPECT_EQ(j.value("key", ""), "vary[0].key");
}

TEST(ErrorFormatJson, ABadUrdfNamesItsElement) {
  const json j = json_error_of("check-model tests/data/urdf/zero_axis.urdf");
  EXPECT_EQ(j.value("file", ""), "tests/data/urdf/zero_axis.urdf");
  EXPECT_EQ(j.value("line", 0), 27);
  EXPECT_EQ(j.value("key", ""), "joint 'hinge'");
  EXPECT_EQ(j.value("message", ""), "tests/data/urdf/zero_axis.urdf:27: joint 'hinge': axis must be non-zero (got 0 0 0)");
}

TEST(ErrorFormatJson, ABadOptionIsKeyedByTheOption) {
  const json bad_value = json_error_of("campaign report tests/data --threads 0");
  EXPECT_EQ(bad_value.value("key", ""), "--threads");
  EXPECT_EQ(bad_value.value("message", ""), "--threads: expected a whole number from 1 to 256, got '0'");
  const json unknown = json_error_of("run scenarios/lqr_balance.yaml --out /nonexistent/run --qiuet");
  EXPECT_EQ(unknown.value("key", ""), "--qiuet");
  EXPECT_EQ(unknown.value("hint", ""), "did you mean '--quiet'?");
  // Given before the command, too.
  const testing::CommandResult r = testing::run_cartpole("--error-format json run");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(json::parse(r.output).value("key", ""), "scenario") << r.output;
}

TEST(ErrorFormatJson, TextStaysTheDefault) {
  const testing::CommandResult r = testing::run_cartpole("check-model tests/data/urdf/zero_axis.urdf");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.output, "error: tests/data/urdf/zero_axis.urdf:27: joint 'hinge': axis must be non-zero (got 0 0 0)\n");
}

}  // namespace
}  // namespace cartpole
