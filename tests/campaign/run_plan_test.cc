#include "src/campaign/run_plan.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "cartpole/core/error.h"
#include "src/campaign/distribution_registry.h"

namespace cartpole {
namespace {

const Campaign& campaign() {
  static const Campaign c = load_campaign("tests/data/campaigns/grid_and_draws.yaml");
  return c;
}

TEST(RunPlan, IsAPureFunctionOfTheIndex) {
  for (long long i = 0; i < campaign().runs(); ++i) {
    const PlannedRun a = plan_run(campaign(), i), b = plan_run(campaign(), i);
    EXPECT_EQ(a.values, b.values);
    EXPECT_EQ(a.seed, b.seed);
  }
}

TEST(RunPlan, WalksTheGridWithTheLastAxisFastestAndSamplesInnermost) {
  // 4 samples per grid point; grid (mass 3) x (theta 2).
  EXPECT_EQ(plan_run(campaign(), 0).values[0].second, "0.1");
  EXPECT_EQ(plan_run(campaign(), 0).values[1].second, "0.1");
  EXPECT_EQ(plan_run(campaign(), 3).values[1].second, "0.1");
  EXPECT_EQ(plan_run(campaign(), 4).values[1].second, "0.6");
  EXPECT_EQ(plan_run(campaign(), 8).values[0].second, "0.2");
  EXPECT_EQ(plan_run(campaign(), 23).values[0].second, "0.3");
  EXPECT_THROW(plan_run(campaign(), 24), Error);
  EXPECT_THROW(plan_run(campaign(), -1), Error);
}

TEST(RunPlan, SeedsAndDrawsDifferBetweenRuns) {
  std::set<std::uint64_t> seeds;
  std::set<std::string> noise;
  for (long long i = 0; i < campaign().runs(); ++i) {
    const PlannedRun run = plan_run(campaign(), i);
    seeds.insert(run.seed);
    noise.insert(run.values[2].second);
    const double v = std::stod(run.values[2].second);
    EXPECT_GE(v, 0.0);
    EXPECT_LT(v, 1e-3);
  }
  EXPECT_EQ(seeds.size(), 24u);
  EXPECT_EQ(noise.size(), 24u);
}

TEST(RunPlan, OverridesCarryTheValuesTheSeedAndTheCompareConfiguration) {
  const PlannedRun run = plan_run(campaign(), 5);
  const std::vector<std::string> base = run.overrides(campaign(), false);
  ASSERT_EQ(base.size(), 5u);
  EXPECT_EQ(base[0], "model_overrides.links.pole.mass=0.1");
  EXPECT_EQ(base[4], "seed=" + std::to_string(run.seed));
  const std::vector<std::string> compare = run.overrides(campaign(), true);
  ASSERT_EQ(compare.size(), 6u);
  EXPECT_EQ(compare[5].rfind("controller=", 0), 0u);
}

// A distribution's recipe as a campaign axis `{<name>: <settings>}` reads it.
std::shared_ptr<const DistributionRecipe> recipe(const std::string& name, const std::string& settings) {
  auto source = std::make_shared<YamlSource>();
  source->file = "test.yaml";
  YamlReader axis(YAML::Load("{" + name + ": " + settings + "}"), "vary[0]", source, YAML::Node(YAML::NodeType::Map));
  return distribution_registry().get(name, "test").read(axis, name);
}

// The distributions, by their moments over many draws of a one-axis campaign built in code.
TEST(RunPlan, DrawsFollowTheirDistributions) {
  Campaign c = campaign();
  c.axes = {c.axes[2]};
  c.samples = 20000;
  auto moments = [&](const std::string& name, const std::string& settings) {
    c.axes[0].distribution_name = name;
    c.axes[0].distribution = recipe(name, settings);
    double sum = 0, sq = 0;
    for (long long i = 0; i < c.samples; ++i) {
      const double v = std::stod(plan_run(c, i).values[0].second);
      sum += v, sq += v * v;
    }
    const double n = static_cast<double>(c.samples), mean = sum / n;
    return std::pair{mean, std::sqrt(sq / n - mean * mean)};
  };
  const auto [u_mean, u_std] = moments("uniform", "{low: 2, high: 4}");
  EXPECT_NEAR(u_mean, 3.0, 0.02);
  EXPECT_NEAR(u_std, 2.0 / std::sqrt(12.0), 0.01);
  const auto [n_mean, n_std] = moments("normal", "{mean: 1, std: 0.5}");
  EXPECT_NEAR(n_mean, 1.0, 0.02);
  EXPECT_NEAR(n_std, 0.5, 0.01);
  const auto [l_mean, l_std] = moments("lognormal", "{mu: 0, sigma: 0.25}");
  EXPECT_NEAR(l_mean, std::exp(0.25 * 0.25 / 2), 0.01);
  (void)l_std;
}

}  // namespace
}  // namespace cartpole
