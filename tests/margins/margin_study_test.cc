// The acceptance case of issue 22: on the closed-form plant with LQR, no saturation and a small
// initial angle, the measured delay margin and lower gain margin agree with the linear
// prediction within the search tolerance, and so does the upper one. 30 s runs (cheap on the
// closed-form plant): the lower gain margin is a slow real mode crossing z = 1, which a shorter run
// cannot tell from decaying.
#include "src/margins/margin_study.h"

#include <gtest/gtest.h>

#include <cmath>

#include "cartpole/core/error.h"

namespace cartpole {
namespace {

const std::vector<std::string> kSmallAngleAnalytic = {"plant.engine=analytic", "initial_state.theta=0.01",
                                                      "duration=30", "actuator.force_limit=1e9"};

TEST(MarginStudy, MeasuredDelayAndGainMarginsAgreeWithTheLinearPrediction) {
  const MarginRuns runs("scenarios/lqr_balance.yaml", kSmallAngleAnalytic, PassCriterion::decaying);
  MarginStudySettings settings;
  settings.only = {"delay", "gain_down", "gain_up"};
  settings.tolerance = 0.02;
  settings.workers = 2;
  settings.out = "margins_out";
  const MarginStudy study = run_margin_study(runs, settings);
  ASSERT_EQ(study.rows.size(), 3u);
  for (const MarginRow& row : study.rows) {
    SCOPED_TRACE(row.knob.name);
    ASSERT_EQ(row.search.outcome, BoundaryOutcome::found) << row.search.message;
    ASSERT_TRUE(row.predicted.has_value()) << row.predicted_note;
    EXPECT_NEAR(row.search.boundary(), *row.predicted, row.tolerance);
    ASSERT_TRUE(row.agrees.has_value());
    EXPECT_TRUE(*row.agrees);
    EXPECT_TRUE(row.violations.empty());
    EXPECT_LE(row.runs.size(), 12u);
    // The reproduce commands set what the boundary runs had.
    EXPECT_NE(row.pass_command.find("cartpole run scenarios/lqr_balance.yaml --out margins_out/runs/" + row.knob.name +
                                    "_pass --set plant.engine=analytic"),
              std::string::npos)
        << row.pass_command;
  }
  EXPECT_EQ(study.rows[0].knob.name, "delay");
  EXPECT_NEAR(study.rows[0].search.boundary(), 0.0864, 0.006);
  EXPECT_NEAR(study.rows[1].search.boundary(), 0.378, 0.02);
  EXPECT_NEAR(study.rows[2].search.boundary(), 151.4, 7.0);
  EXPECT_EQ(study.runs,
            static_cast<long long>(study.rows[0].runs.size() + study.rows[1].runs.size() + study.rows[2].runs.size()));
  // The phase margin the measured delay implies, beside the predicted one.
  ASSERT_TRUE(phase_margin_from_measured_delay(study).has_value());
  EXPECT_NEAR(*phase_margin_from_measured_delay(study), *study.predicted.margins.phase_margin_deg, 4.0);
}

TEST(MarginStudy, SaysWhichAssumptionTheEngineViolatesWhenTheyDisagree) {
  // A 20 N force limit from 0.2 rad: the loop saturates and the delay margin shrinks.
  const MarginRuns runs("scenarios/lqr_balance.yaml", {"plant.engine=analytic", "duration=4", "actuator.force_limit=20"},
                        PassCriterion::status);
  MarginStudySettings settings;
  settings.only = {"delay"};
  settings.tolerance = 0.02;
  const MarginStudy study = run_margin_study(runs, settings);
  const MarginRow& row = study.rows.at(0);
  ASSERT_EQ(row.search.outcome, BoundaryOutcome::found) << row.search.message;
  ASSERT_TRUE(row.agrees.has_value());
  EXPECT_FALSE(*row.agrees) << row.search.boundary() << " vs " << *row.predicted;
  ASSERT_FALSE(row.violations.empty());
  EXPECT_EQ(row.violations[0].rfind("saturation: the actuator limited the force in ", 0), 0u) << row.violations[0];
}

TEST(MarginStudy, RefusesNamesTheScenarioHasNoMarginOf) {
  const MarginRuns runs("scenarios/lqr_balance.yaml", {"duration=1"}, PassCriterion::status);
  MarginStudySettings settings;
  settings.only = {"dealy"};
  try {
    run_margin_study(runs, settings);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()),
              "--only: 'dealy' is not a margin of scenarios/lqr_balance.yaml (did you mean 'delay'?); its margins are "
              "delay, gain_down, gain_up, theta_noise, pole_mass, pole_com, cart_friction");
  }
  settings.only.clear();
  settings.brackets = {{"gain_up", {2.0, 1.0}}};
  EXPECT_THROW(run_margin_study(runs, settings), Error);
  EXPECT_EQ(runs.runs_done(), 0);
}

TEST(MarginStudy, PredictsAModelMismatchBoundaryFromTheLinearLoop) {
  const MarginRuns runs("scenarios/lqr_balance.yaml", {"plant.engine=analytic"}, PassCriterion::status);
  const Scenario scenario = runs.load();
  const PredictedMargins predicted = predict_margins(scenario);
  for (const MarginKnob& knob : standard_margins(scenario, &predicted)) {
    if (knob.name != "pole_mass") continue;
    // The controller keeps its nominal: the pole mass changes only in the plant.
    const std::vector<std::string> lines = knob.overrides(2.0);
    EXPECT_EQ(lines.back(), "model_overrides.links.pole.mass=0.4");
    EXPECT_EQ(lines.front(), "controller.nominal.cart_mass=0.5");
    const std::optional<double> boundary = linear_stability_boundary(runs, knob, 1.0, 10.0);
    ASSERT_TRUE(boundary.has_value());
    EXPECT_TRUE(predict_margins(runs.load(knob.overrides(*boundary * 0.99))).unavailable == std::nullopt);
    EXPECT_TRUE(predict_margins(runs.load(knob.overrides(*boundary * 1.01))).unavailable.has_value());
    return;
  }
  FAIL() << "no pole_mass margin";
}

}  // namespace
}  // namespace cartpole
