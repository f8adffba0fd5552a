// compile_scenario / CompiledScenario::with_overrides: a derived scenario equals the file compiled
// afresh with all the overrides, reads no file again, and its RunLayout is the run's tape layout.
#include "cartpole/scenario/compiled_scenario.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "cartpole/core/error.h"
#include "cartpole/run/scenario_run.h"
#include "tests/support/temp_files.h"
#include "src/scenario/scenario.h"

namespace cartpole {
namespace {
namespace fs = std::filesystem;

struct Derivation {
  std::string file;
  std::vector<std::string> base, run;
};

// Every shipped scenario, with base and run overrides of the kinds campaigns use: model
// overrides, sensors, seeds, the controller, the engine, disturbances, the duration.
std::vector<Derivation> derivations() {
  std::vector<Derivation> list;
  for (const auto& entry : fs::directory_iterator("scenarios")) {
    if (entry.path().extension() != ".yaml") continue;
    list.push_back({entry.path().string(), {}, {"seed=7"}});
    list.push_back({entry.path().string(), {"duration=0.5"}, {"model_overrides.links.pole.mass=0.15", "seed=3"}});
    list.push_back({entry.path().string(), {"sensors.theta.noise_std=1e-3"}, {"plant.engine=analytic"}});
  }
  list.push_back({"scenarios/lab.yaml", {"controller={type: lqr, rate_hz: 500}"}, {"duration=2"}});
  return list;
}

TEST(CompiledScenario, ADerivedScenarioEqualsTheFileCompiledWithAllTheOverrides) {
  for (const Derivation& d : derivations()) {
    SCOPED_TRACE(d.file + " base " + ::testing::PrintToString(d.base) + " run " + ::testing::PrintToString(d.run));
    std::vector<std::string> all = d.base;
    all.insert(all.end(), d.run.begin(), d.run.end());
    const CompiledScenario fresh = compile_scenario(d.file, all);
    const CompiledScenario derived = compile_scenario(d.file, d.base).with_overrides(d.run);
    EXPECT_EQ(derived.resolved_yaml(), fresh.resolved_yaml());
    EXPECT_EQ(derived.overrides(), all);
    EXPECT_EQ(derived->model.links.size(), fresh->model.links.size());
    EXPECT_EQ(derived->model_override_changes.size(), fresh->model_override_changes.size());
    EXPECT_EQ(derived.layout().controller_channels, fresh.layout().controller_channels);
    EXPECT_EQ(derived.layout().disturbance_columns, fresh.layout().disturbance_columns);
    EXPECT_EQ(derived.layout().tape_bytes, fresh.layout().tape_bytes);
  }
}

TEST(CompiledScenario, ADerivedRunIsBitIdenticalToAFreshOne) {
  const std::vector<std::string> run = {"duration=1", "model_overrides.links.pole.mass=0.25", "seed=5"};
  const ScenarioRun fresh = run_scenario(compile_scenario("scenarios/lab.yaml", run));
  const ScenarioRun derived = run_scenario(compile_scenario("scenarios/lab.yaml").with_overrides(run));
  ASSERT_EQ(fresh.result.tape.rows(), derived.result.tape.rows());
  for (size_t k = 0; k < fresh.result.tape.rows(); ++k) {
    ASSERT_EQ(fresh.result.tape.true_state[k].theta, derived.result.tape.true_state[k].theta) << "row " << k;
    ASSERT_EQ(fresh.result.tape.force_applied[k], derived.result.tape.force_applied[k]) << "row " << k;
  }
  EXPECT_EQ(fresh.metrics.values, derived.metrics.values);
}

TEST(CompiledScenario, DerivingReadsNoFileAgain) {
  // A copy of a scenario and its model: after compiling, both are removed, and derived runs still
  // compile (from the text and the model read once), with the model_overrides applied afresh.
  const fs::path dir = cartpole::testing::fresh_directory("compiled_scenario_no_reread");
  fs::copy_file("models/cartpole.urdf", dir / "cartpole.urdf");
  std::string text = cartpole::testing::read_file("scenarios/lqr_balance.yaml");
  const std::string model_line = "model: ../models/cartpole.urdf";
  ASSERT_NE(text.find(model_line), std::string::npos);
  text.replace(text.find(model_line), model_line.size(), "model: cartpole.urdf");
  cartpole::testing::write_file(dir / "s.yaml", text);
  const CompiledScenario base = compile_scenario((dir / "s.yaml").string());
  fs::remove(dir / "s.yaml");
  fs::remove(dir / "cartpole.urdf");
  const CompiledScenario heavier = base.with_overrides({"model_overrides.links.pole.mass=0.3"});
  ASSERT_EQ(heavier->model_override_changes.size(), 1u);
  EXPECT_NE(heavier->model_override_changes[0].after, heavier->model_override_changes[0].before);
  // The base's own model is untouched by the derivation.
  EXPECT_TRUE(base->model_override_changes.empty());
  EXPECT_EQ(base.with_overrides({}).resolved_yaml(), base.resolved_yaml());
}

TEST(CompiledScenario, ErrorsOfDerivedOverridesNameTheFileAndTheOverride) {
  const CompiledScenario base = compile_scenario("scenarios/lab.yaml");
  try {
    base.with_overrides({"controller.rate_hzz=5"});
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("scenarios/lab.yaml: --set controller.rate_hzz: unknown parameter"),
              std::string::npos)
        << e.what();
  }
}

TEST(CompiledScenario, TheLayoutIsTheTapeOfTheRun) {
  // lab.yaml has disturbances; pct_rbfn has controller channels.
  for (const char* file : {"scenarios/lab.yaml", "scenarios/paper_case2.yaml"}) {
    const CompiledScenario scenario = compile_scenario(file, {"duration=0.2"});
    const ScenarioRun run = run_scenario(scenario);
    EXPECT_EQ(scenario.layout().disturbance_columns, run.result.tape.disturbance_columns) << file;
    EXPECT_EQ(scenario.layout().controller_channels, run.result.tape.controller_channels) << file;
    EXPECT_EQ(static_cast<size_t>(scenario.layout().steps) + 1, run.result.tape.rows()) << file;
    EXPECT_EQ(scenario.layout().disturbance_labels, run.disturbance_labels) << file;
  }
}

TEST(CompiledScenario, AScenarioBuiltInCodeRunsButCannotDerive) {
  Scenario edited = compile_scenario("scenarios/lab.yaml", {"duration=0.1"}).scenario();
  edited.model = ModelDescription{};  // compile_scenario(Scenario) loads it again
  const CompiledScenario compiled = compile_scenario(edited);
  EXPECT_FALSE(compiled->model.links.empty());
  EXPECT_EQ(run_scenario(compiled).result.status, RunStatus::completed);
  try {
    compiled.with_overrides({"seed=1"});
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("a scenario built in code has no file to apply --set overrides to"),
              std::string::npos)
        << e.what();
  }
}

TEST(CompiledScenario, DerivesOnSeveralThreadsAtOnce) {
  const CompiledScenario base = compile_scenario("scenarios/lab.yaml", {"duration=0.2"});
  std::vector<std::string> resolved(8);
  std::vector<std::thread> threads;
  for (size_t i = 0; i < resolved.size(); ++i) {
    threads.emplace_back([&, i] {
      resolved[i] = base.with_overrides({"seed=" + std::to_string(i % 2)}).resolved_yaml();
    });
  }
  for (std::thread& t : threads) t.join();
  for (size_t i = 2; i < resolved.size(); ++i) EXPECT_EQ(resolved[i], resolved[i % 2]);
  EXPECT_NE(resolved[0], resolved[1]);
}

}  // namespace
}  // namespace cartpole
