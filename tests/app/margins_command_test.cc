// `cartpole margins` end to end: the table, summary.json and report.html of a short study, and a
// search that found no boundary beside one that did (a row, exit 0). Its bad command lines are in
// the catalogue (bad_command_lines_test.cc).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>

#include "tests/support/cartpole_command.h"

namespace cartpole {
namespace {

namespace fs = std::filesystem;

TEST(MarginsCommand, WritesTheTableTheSummaryAndTheReport) {
  const fs::path out = fs::path(::testing::TempDir()) / ("margins_command_" + std::to_string(::getpid()));
  fs::remove_all(out);
  const testing::CommandResult r = testing::run_cartpole(
      "margins scenarios/lqr_balance.yaml --out " + out.string() +
      " --set plant.engine=analytic --set duration=2 --only gain_down --only theta_noise --bracket theta_noise=0:0.001"
      " --tolerance 0.05 --workers 2");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("gain_down             1    "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("theta_noise           rad  both ends pass"), std::string::npos) << r.output;
  std::ifstream summary_file(out / "summary.json");
  const nlohmann::json summary = nlohmann::json::parse(summary_file);
  ASSERT_EQ(summary["margins"].size(), 2u);
  EXPECT_EQ(summary["margins"][0]["name"], "gain_down");
  EXPECT_EQ(summary["margins"][0]["outcome"], "found");
  EXPECT_EQ(summary["margins"][1]["outcome"], "both ends pass");
  const std::string pass_command = summary["margins"][0]["reproduce"]["pass"];
  EXPECT_EQ(pass_command.rfind("cartpole run scenarios/lqr_balance.yaml --out " + (out / "runs/gain_down_pass").string(), 0), 0u)
      << pass_command;
  // The reproduce command gives a passing run (the binary in place of `cartpole`).
  const fs::path run = out / "runs/gain_down_pass";
  const testing::CommandResult again = testing::run_cartpole(pass_command.substr(std::string("cartpole ").size()) + " --quiet");
  EXPECT_EQ(again.exit_code, 0) << again.output;
  EXPECT_TRUE(fs::is_regular_file(run / "metrics.json"));
  std::ifstream page(out / "report.html");
  const std::string html((std::istreambuf_iterator<char>(page)), std::istreambuf_iterator<char>());
  EXPECT_NE(html.find("Measured margins"), std::string::npos);
  for (const auto& entry : fs::directory_iterator(out)) {
    EXPECT_EQ(entry.path().filename().string().find(".tmp"), std::string::npos) << entry.path();
  }
  fs::remove_all(out);
}

}  // namespace
}  // namespace cartpole
