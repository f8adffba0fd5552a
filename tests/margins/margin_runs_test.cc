#include "src/margins/margin_runs.h"

#include <gtest/gtest.h>

#include "cartpole/core/error.h"

namespace cartpole {
namespace {

const std::vector<std::string> kAnalytic = {"plant.engine=analytic"};

TEST(MarginRuns, KeepsWhatTheComparisonNeedsOfEachRun) {
  const MarginRuns runs("scenarios/lqr_balance.yaml", kAnalytic, PassCriterion::status);
  const RunFacts nominal = runs.run({"duration=2"});
  EXPECT_TRUE(nominal.passed);
  EXPECT_EQ(nominal.result, "completed");
  EXPECT_EQ(nominal.status, RunStatus::completed);
  EXPECT_NEAR(nominal.max_abs_theta, 0.2, 1e-12);  // the start
  EXPECT_EQ(nominal.limiting_fraction, 0.0);
  EXPECT_EQ(nominal.friction_fraction, 0.0);
  // Too little gain: the pole falls, and the result says when.
  const RunFacts weak = runs.run({"duration=5", "actuator.gain=0.1"});
  EXPECT_FALSE(weak.passed);
  EXPECT_EQ(weak.result.rfind("fell at ", 0), 0u) << weak.result;
  // A force limit that acts, and friction that acts.
  const RunFacts limited = runs.run({"duration=2", "actuator.force_limit=2"});
  EXPECT_GT(limited.limiting_fraction, 0.0);
  EXPECT_EQ(limited.max_abs_force, 2.0);
  const RunFacts rubbing = runs.run({"duration=2", "model_overrides.joints.cart_slide.friction=1"});
  EXPECT_GT(rubbing.friction_fraction, 0.0);
  EXPECT_EQ(runs.runs_done(), 4);
}

TEST(MarginRuns, DecayingFailsALimitCycleThatStatusPasses) {
  // Just above the upper gain margin (151.4) the force chatters at 500 Hz and the nonlinearity
  // holds |theta| near 0.18 rad: the run completes but does not die out.
  const std::vector<std::string> chatter = {"initial_state.theta=0.01", "actuator.gain=155", "duration=4"};
  const RunFacts status = MarginRuns("scenarios/lqr_balance.yaml", kAnalytic, PassCriterion::status).run(chatter);
  EXPECT_TRUE(status.passed);
  const RunFacts decaying = MarginRuns("scenarios/lqr_balance.yaml", kAnalytic, PassCriterion::decaying).run(chatter);
  EXPECT_FALSE(decaying.passed);
  EXPECT_EQ(decaying.result.rfind("completed, not decaying (max |theta| ", 0), 0u) << decaying.result;
  const RunFacts calm = MarginRuns("scenarios/lqr_balance.yaml", kAnalytic, PassCriterion::decaying)
                            .run({"initial_state.theta=0.01", "duration=4"});
  EXPECT_TRUE(calm.passed) << calm.result;
  // A start at the upright with nothing to disturb it stays there: at rest, it passes.
  const RunFacts upright = MarginRuns("scenarios/lqr_balance.yaml", kAnalytic, PassCriterion::decaying)
                               .run({"initial_state.theta=0", "duration=1"});
  EXPECT_TRUE(upright.passed) << upright.result;
}

TEST(MarginRuns, RunsABatchOnThreadsInTheOrderGiven) {
  const MarginRuns runs("scenarios/lqr_balance.yaml", kAnalytic, PassCriterion::status);
  const std::vector<RunFacts> facts = runs.run_all(
      {{"duration=1", "actuator.gain=0.05"}, {"duration=1"}, {"duration=1", "actuator.gain=2"}}, 2);
  ASSERT_EQ(facts.size(), 3u);
  EXPECT_EQ(facts[0].overrides.back(), "actuator.gain=0.05");
  EXPECT_EQ(facts[2].overrides.back(), "actuator.gain=2");
  EXPECT_TRUE(facts[1].passed);
  // A bad override is the scenario reader's error, naming the key.
  try {
    runs.run_all({{"duration=1"}, {"actuator.gain=-1"}}, 2);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("actuator.gain"), std::string::npos) << e.what();
  }
}

TEST(MarginRuns, TheReproduceCommandQuotesEveryWord) {
  const MarginRuns runs("scenarios/lqr_balance.yaml", {"description=$(rm -rf ~)"}, PassCriterion::status);
  EXPECT_EQ(runs.reproduce_command({"actuator.gain=0.5"}, "out dir/gain_down_pass"),
            "cartpole run scenarios/lqr_balance.yaml --out 'out dir/gain_down_pass' --set 'description=$(rm -rf ~)' "
            "--set actuator.gain=0.5");
}

TEST(MarginRuns, NamesTheOptionOfAnUnknownPassCriterion) {
  EXPECT_EQ(pass_criterion_from_string("decaying", "--pass"), PassCriterion::decaying);
  try {
    pass_criterion_from_string("sometimes", "--pass");
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), "--pass: expected status or decaying, got 'sometimes'");
  }
}

}  // namespace
}  // namespace cartpole
