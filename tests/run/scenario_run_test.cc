// Acceptance of the simulator (issue 4): the paper's scenarios against controller.md's reference
// table on both plants, determinism of the outputs, and the lab scenario balancing.
#include "cartpole/run/scenario_run.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "controllers/baselines/pd_controller.h"
#include "src/io/telemetry_csv.h"
#include "src/scenario/scenario.h"

namespace cartpole {
namespace {

// controller.md, "Reference results": analytic plant, controller at 1 kHz ZOH, RK4 1 ms, 20 s.
struct Reference {
  double undershoot, rms, iae, ise, max_u, u_sq, eta_hat, x_final;
};
constexpr Reference kCase1{0.0726, 0.01293, 0.03896, 0.003345, 43.4, 16.85, 2.58, 0.50};
constexpr Reference kCase2{0.0726, 0.01295, 0.04345, 0.003356, 43.4, 151.6, 4.08, 524.3};

double controller_final(const BalanceMetrics& m, const std::string& name) {
  for (const auto& [channel, value] : m.controller_final) {
    if (channel == name) return value;
  }
  ADD_FAILURE() << "no controller channel " << name;
  return 0.0;
}

void expect_reference(const ScenarioRun& run, const Reference& ref, bool disturbed) {
  const BalanceMetrics& m = run.metrics;
  ASSERT_EQ(run.result.status, RunStatus::completed) << run.result.message;
  // Tolerances of controller.md: theta metrics ±3 %, ∫u² and eta_hat ±5 %, max|u| ±10 %,
  // case-2 x(20) ±1 % (case-1 x(20) is given to two digits: ±0.01 m).
  EXPECT_NEAR(m.value("theta_undershoot"), ref.undershoot, 0.03 * ref.undershoot);
  EXPECT_NEAR(m.value("theta_rms"), ref.rms, 0.03 * ref.rms);
  EXPECT_NEAR(m.value("theta_iae"), ref.iae, 0.03 * ref.iae);
  EXPECT_NEAR(m.value("theta_ise"), ref.ise, 0.03 * ref.ise);
  EXPECT_NEAR(m.value("force_max_abs"), ref.max_u, 0.10 * ref.max_u);
  EXPECT_NEAR(m.value("force_sq_integral"), ref.u_sq, 0.05 * ref.u_sq);
  EXPECT_NEAR(controller_final(m, "eta_hat"), ref.eta_hat, 0.05 * ref.eta_hat);
  if (disturbed) {
    EXPECT_NEAR(m.value("cart_x_final"), ref.x_final, 0.01 * ref.x_final);
    ASSERT_EQ(m.windows.size(), 2u);
    EXPECT_NEAR(m.windows[0].theta_peak_abs, 0.0086, 0.03 * 0.0086);
    EXPECT_NEAR(m.windows[1].theta_peak_abs, 0.0020, 0.03 * 0.0020);
  } else {
    EXPECT_NEAR(m.value("cart_x_final"), ref.x_final, 0.01);
  }
}

TEST(PaperScenarios, Case1AnalyticMatchesTheReferenceTable) {
  expect_reference(run_scenario(load_scenario("scenarios/paper_case1_analytic.yaml")), kCase1, false);
}

TEST(PaperScenarios, Case2AnalyticMatchesTheReferenceTable) {
  expect_reference(run_scenario(load_scenario("scenarios/paper_case2_analytic.yaml")), kCase2, true);
}

TEST(PaperScenarios, Case1BulletMatchesTheReferenceTable) {
  expect_reference(run_scenario(load_scenario("scenarios/paper_case1.yaml")), kCase1, false);
}

TEST(PaperScenarios, Case2BulletMatchesTheReferenceTable) {
  expect_reference(run_scenario(load_scenario("scenarios/paper_case2.yaml")), kCase2, true);
}

std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(ScenarioRun, SameScenarioTwiceGivesByteIdenticalOutputs) {
  // The lab scenario exercises the seeded noise, quantization, delay and filters.
  const std::filesystem::path base = std::filesystem::path(::testing::TempDir()) / "determinism";
  for (const char* name : {"a", "b"}) {
    write_run_outputs(run_scenario(load_scenario("scenarios/lab.yaml", {"duration=3"})), (base / name).string());
  }
  for (const char* file : {"telemetry.csv", "metrics.json", "scenario.yaml"}) {
    const std::string a = read_file(base / "a" / file), b = read_file(base / "b" / file);
    EXPECT_FALSE(a.empty()) << file;
    EXPECT_TRUE(a == b) << file << " differs between two runs of the same scenario";
  }
}

TEST(ScenarioRun, ResolvedScenarioReproducesTheRun) {
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / "resolved";
  const ScenarioRun first = run_scenario(load_scenario("scenarios/lab.yaml", {"duration=2"}));
  write_run_outputs(first, (dir / "first").string());
  const ScenarioRun again = run_scenario(load_scenario((dir / "first" / "scenario.yaml").string()));
  write_run_outputs(again, (dir / "again").string());
  EXPECT_TRUE(read_file(dir / "first" / "telemetry.csv") == read_file(dir / "again" / "telemetry.csv"));
}

TEST(ScenarioRun, TelemetryReadsBackExactly) {
  const ScenarioRun run = run_scenario(load_scenario("scenarios/paper_case2_analytic.yaml", {"duration=3"}));
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / "readback";
  write_run_outputs(run, dir.string());
  const Tape tape = read_telemetry_csv((dir / "telemetry.csv").string());
  ASSERT_EQ(tape.rows(), run.result.tape.rows());
  EXPECT_EQ(tape.true_state.back().theta, run.result.tape.true_state.back().theta);
  EXPECT_EQ(tape.controller_channels, run.result.tape.controller_channels);
  EXPECT_EQ(tape.disturbance_values, run.result.tape.disturbance_values);
}

TEST(ScenarioRun, LabScenarioBalances) {
  const ScenarioRun run = run_scenario(load_scenario("scenarios/lab.yaml"));
  ASSERT_EQ(run.result.status, RunStatus::completed) << run.result.message;
  // Balanced: after the initial transient |theta| stays within a few encoder counts.
  double late_peak = 0.0;
  for (size_t k = 0; k < run.result.tape.rows(); ++k) {
    if (run.result.tape.t[k] >= 10.0) late_peak = std::max(late_peak, std::abs(run.result.tape.true_state[k].theta));
  }
  EXPECT_LT(late_peak, 0.01);
  EXPECT_LE(run.metrics.value("force_max_abs"), 30.0);
}

TEST(ScenarioRun, OpenLoopRunFallsAndStillWritesEveryOutput) {
  const ScenarioRun run = run_scenario(load_scenario("scenarios/paper_case1.yaml", {"controller.type=none",
      "controller.r1=~", "controller.r2=~", "controller.r3=~", "controller.k1=~", "controller.k2=~",
      "controller.k3=~", "controller.robust_term=~", "controller.epsilon=~", "controller.ghat_min=~"}));
  EXPECT_EQ(run.result.status, RunStatus::fell);
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / "fell";
  write_run_outputs(run, dir.string());
  for (const char* file : {"telemetry.csv", "metrics.json", "run.json", "scenario.yaml"}) {
    EXPECT_TRUE(std::filesystem::exists(dir / file)) << file;
  }
  EXPECT_NE(read_file(dir / "metrics.json").find("\"status\": \"fell\""), std::string::npos);
}

}  // namespace
}  // namespace cartpole

namespace cartpole {
namespace {

// A controller object of the caller's runs instead of the scenario's, and the run directory says
// so instead of describing the scenario's controller.
TEST(ScenarioRun, ACallersControllerRunsAndTheResolvedScenarioNamesIt) {
  const Scenario scenario = load_scenario("scenarios/lqr_balance.yaml", {"duration=2"});
  PdConfig config;
  config.kp_x = 1.0;
  config.kd_x = 2.0;
  PdController pd(config);
  const ScenarioRun run = run_scenario(scenario, pd);
  EXPECT_EQ(run.controller_type, "pd");
  EXPECT_FALSE(run.controller_from_scenario);
  EXPECT_EQ(run.result.tape.controller_channels, pd.channel_names());
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / "callers_controller";
  write_run_outputs(run, dir.string());
  const std::string resolved = read_file(dir / "scenario.yaml");
  EXPECT_NE(resolved.find("object of type 'pd' provided by the calling program"), std::string::npos) << resolved;
  const YAML::Node written = YAML::LoadFile((dir / "scenario.yaml").string());
  EXPECT_EQ(written["controller"]["type"].as<std::string>(), "pd");
  EXPECT_FALSE(written["controller"]["q_theta"].IsDefined());  // the LQR's fields are not claimed
  EXPECT_TRUE(run_scenario(scenario).controller_from_scenario);
}

}  // namespace
}  // namespace cartpole
