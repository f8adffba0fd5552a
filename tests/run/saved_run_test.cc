// load_saved_run() (src/run/saved_run.cc): a run directory read back for plot and render.
#include "src/run/saved_run.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "cartpole/core/error.h"
#include "cartpole/run/scenario_run.h"
#include "tests/support/temp_files.h"
#include "src/scenario/scenario.h"

namespace cartpole {
namespace {

// A controller object of a type no registry knows, as a program linking cartpole (or a Python
// object given to cartpole.run) provides.
class OwnController final : public Controller {
 public:
  std::string type() const override { return "own_controller"; }
  void reset() override {}
  double update(const SensedState& sensed) override { return 30.0 * sensed.theta + 3.0 * sensed.theta_dot; }
  const std::vector<std::string>& channel_names() const override { return names_; }
  std::vector<double> channel_values() const override { return {}; }

 private:
  std::vector<std::string> names_;
};

TEST(LoadSavedRun, ReadsARunOfAControllerObjectWhoseTypeIsNotRegistered) {
  const std::filesystem::path dir = testing::fresh_directory("saved_run_own_controller");
  OwnController controller;
  const ScenarioRun run = run_scenario(load_scenario("scenarios/lqr_balance.yaml", {"duration=0.05"}), controller);
  write_run_outputs(run, dir.string());
  const SavedRun saved = load_saved_run(dir.string());
  EXPECT_EQ(saved.scenario.name, "lqr_balance");
  ASSERT_EQ(saved.tape.rows(), run.result.tape.rows());
  EXPECT_EQ(saved.tape.force_command.back(), run.result.tape.force_command.back());
  // Nothing of the controller is needed to plot or render: it is loaded as the zero-force one.
  EXPECT_EQ(saved.scenario.controller_type, "none");
}

TEST(LoadSavedRun, KeepsAScenarioControllerItCanBuild) {
  const std::filesystem::path dir = testing::fresh_directory("saved_run_scenario_controller");
  write_run_outputs(run_scenario(load_scenario("scenarios/lqr_balance.yaml", {"duration=0.05"})), dir.string());
  EXPECT_EQ(load_saved_run(dir.string()).scenario.controller_type, "lqr");
}

}  // namespace
}  // namespace cartpole
