// The files a run of a scenario reads, which identify a campaign (cartpole/campaign/campaign_file.h).
#include <gtest/gtest.h>

#include <filesystem>

#include "src/scenario/scenario.h"

namespace cartpole {
namespace {

namespace fs = std::filesystem;

std::string absolute(const std::string& path) { return fs::absolute(path).lexically_normal().string(); }

TEST(ScenarioInputFiles, AreTheScenarioAndItsModel) {
  const Scenario s = load_scenario("tests/data/campaigns/short_lqr_scenario.yaml");
  EXPECT_EQ(scenario_input_files(s), (std::vector<std::string>{absolute("tests/data/campaigns/short_lqr_scenario.yaml"),
                                                               absolute("models/cartpole.urdf")}));
}

TEST(ScenarioInputFiles, IncludeAModelAndANominalUrdfNamedByOverrides) {
  const Scenario s = load_scenario("tests/data/campaigns/short_lqr_scenario.yaml",
                                   {"model=../../../models/cartpole_track_1m.urdf",
                                    "controller.nominal.urdf=../../../models/cartpole_variant.urdf"});
  EXPECT_EQ(scenario_input_files(s),
            (std::vector<std::string>{absolute("tests/data/campaigns/short_lqr_scenario.yaml"),
                                      absolute("models/cartpole_track_1m.urdf"), absolute("models/cartpole_variant.urdf")}));
}

}  // namespace
}  // namespace cartpole
