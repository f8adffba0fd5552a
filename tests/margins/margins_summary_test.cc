// The table and summary.json of a study made by hand (no runs): what each row says.
#include <gtest/gtest.h>

#include "src/margins/margins_output.h"

namespace cartpole {
namespace {

MarginStudy hand_made_study() {
  MarginStudy study;
  study.scenario_file = "scenarios/lqr_balance.yaml";
  study.scenario_name = "lqr_balance";
  study.predicted = predict_margins(load_scenario("scenarios/lqr_balance.yaml"));
  MarginRow found;
  found.knob.name = "delay";
  found.knob.unit = "s";
  found.lower = 0.0;
  found.upper = 0.25;
  found.tolerance = 0.0025;
  found.search.outcome = BoundaryOutcome::found;
  found.search.pass_value = 0.086;
  found.search.fail_value = 0.088;
  found.search.probes = {{0.0, {true, "completed", 0}}, {0.25, {false, "fell at 1 s", 1}}};
  found.runs.resize(2);
  found.predicted = 0.0864;
  found.agrees = true;
  found.pass_command = "cartpole run scenarios/lqr_balance.yaml --out d/runs/delay_pass --set sensors.x.delay=0.086";
  found.fail_command = "cartpole run scenarios/lqr_balance.yaml --out d/runs/delay_fail --set sensors.x.delay=0.088";
  MarginRow refused;
  refused.knob.name = "theta_noise";
  refused.knob.unit = "rad";
  refused.search.outcome = BoundaryOutcome::both_pass;
  refused.search.message = "both ends pass (0: completed; 1: completed): the bracket does not bracket a boundary";
  refused.tolerance = 0.01;
  study.rows = {found, refused};
  study.runs = 2;
  return study;
}

TEST(MarginsSummary, TheTableHasARowPerMarginAndSaysWhyOneWasRefused) {
  const MarginStudy study = hand_made_study();
  const std::string table = margins_table(&study, nullptr);
  EXPECT_NE(table.find("predicted (linear loop at 1000 Hz): gain 0.3776 .. 151.4, phase 62.33 deg, delay 0.08637 s"),
            std::string::npos)
      << table;
  EXPECT_NE(table.find("delay                 s    0.087      0.0864     0.0025     yes   2"), std::string::npos) << table;
  EXPECT_NE(table.find("theta_noise           rad  both ends pass -"), std::string::npos) << table;
  EXPECT_NE(table.find("    both ends pass (0: completed; 1: completed)"), std::string::npos) << table;
}

TEST(MarginsSummary, TheJsonHoldsEveryProbeThePredictionAndTheReproduceCommands) {
  const MarginStudy study = hand_made_study();
  const nlohmann::ordered_json j = margins_summary_json(&study, nullptr, "scenarios/lqr_balance.yaml", "cartpole margins x");
  EXPECT_EQ(j["command"], "cartpole margins x");
  EXPECT_NEAR(j["predicted"]["delay_margin_s"].get<double>(), 0.08637, 1e-5);
  ASSERT_EQ(j["margins"].size(), 2u);
  const auto& delay = j["margins"][0];
  EXPECT_EQ(delay["outcome"], "found");
  EXPECT_DOUBLE_EQ(delay["measured"].get<double>(), 0.087);
  EXPECT_EQ(delay["agrees"], true);
  EXPECT_EQ(delay["probes"].size(), 2u);
  EXPECT_EQ(delay["probes"][1]["result"], "fell at 1 s");
  EXPECT_EQ(delay["reproduce"]["fail"], study.rows[0].fail_command);
  const auto& noise = j["margins"][1];
  EXPECT_TRUE(noise["measured"].is_null());
  EXPECT_EQ(noise["outcome"], "both ends pass");
  EXPECT_FALSE(noise.contains("reproduce"));
  EXPECT_NEAR(j["phase_margin_from_measured_delay_deg"].get<double>(), 62.9, 0.5);
  EXPECT_FALSE(j.contains("region"));
}

}  // namespace
}  // namespace cartpole
