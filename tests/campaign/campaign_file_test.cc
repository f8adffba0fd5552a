#include "cartpole/campaign/campaign_file.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <set>

#include "cartpole/core/error.h"
#include "src/campaign/distribution_registry.h"
#include "src/scenario/scenario.h"

namespace cartpole {
namespace {

using ::testing::HasSubstr;
const std::string kDir = "tests/data/campaigns/";

std::string load_error(const std::string& file) {
  try {
    load_campaign(kDir + file);
  } catch (const Error& e) {
    return e.what();
  }
  ADD_FAILURE() << file << " loaded";
  return "";
}

TEST(CampaignFile, ReadsGridAxesDrawsCriteriaAndCompare) {
  const Campaign c = load_campaign(kDir + "grid_and_draws.yaml");
  EXPECT_EQ(c.name, "grid_and_draws");
  ASSERT_EQ(c.axes.size(), 4u);
  EXPECT_EQ(c.axes[0].values, (std::vector<std::string>{"0.1", "0.2", "0.3"}));
  EXPECT_TRUE(c.axes[1].grid());
  EXPECT_TRUE(c.axes[2].random());
  EXPECT_EQ(axis_kind_name(c.axes[2]), "uniform");
  EXPECT_EQ(axis_kind_name(c.axes[3]), "choice");
  ASSERT_NE(c.axes[3].distribution, nullptr);
  EXPECT_EQ(c.axes[3].distribution->listed_values(), (std::vector<std::string>{"-0.1", "0.0", "0.1"}));
  EXPECT_EQ(c.grid_points(), 6);
  EXPECT_EQ(c.runs(), 24);
  ASSERT_EQ(c.pass.size(), 1u);
  EXPECT_EQ(c.pass[0].metric, "theta_peak_abs");
  EXPECT_EQ(*c.pass[0].max, 0.5);
  ASSERT_TRUE(c.has_compare());
  EXPECT_EQ(c.compare[0].first, "controller");
  EXPECT_EQ(c.digest.size(), 64u);
  EXPECT_EQ(load_campaign(kDir + "grid_and_draws.yaml").digest, c.digest);
}

TEST(CampaignFile, EveryShippedCampaignLoads) {
  // Loading checks every axis and the compare keys against the base scenario, so a renamed field
  // or scenario breaks this test, not a user's first run.
  // name -> (axes, runs per configuration)
  const std::map<std::string, std::pair<std::size_t, long long>> shape = {
      {"mismatch_pole", {2, 121}}, {"lab_noise", {7, 500}}, {"track_starts", {3, 175}},
      {"track_noise_delay", {2, 48}}, {"track_friction", {3, 54}}};
  std::size_t shipped = 0;
  for (const auto& entry : std::filesystem::directory_iterator("campaigns")) {
    if (entry.path().extension() != ".yaml") continue;
    ++shipped;
    const std::string name = entry.path().stem().string();
    SCOPED_TRACE(name);
    const Campaign c = load_campaign(entry.path().string());
    ASSERT_TRUE(shape.count(name)) << "a new shipped campaign: add it here";
    EXPECT_EQ(c.axes.size(), shape.at(name).first);
    EXPECT_EQ(c.runs(), shape.at(name).second);
  }
  EXPECT_EQ(shipped, shape.size());
}

TEST(CampaignFile, LogspaceEndsAreExactAndGeometric) {
  const Campaign c = load_campaign("campaigns/mismatch_pole.yaml");
  const std::vector<std::string>& mass = c.axes[0].values;
  ASSERT_EQ(mass.size(), 11u);
  EXPECT_EQ(mass.front(), "0.1");
  EXPECT_EQ(mass.back(), "0.4");
  EXPECT_NEAR(std::stod(mass[5]), 0.2, 1e-15);  // the geometric middle of 0.1 and 0.4
}

TEST(CampaignFile, MistakesAreErrorsAtTheirLine) {
  EXPECT_THAT(load_error("bad_unknown_key.yaml"),
              HasSubstr("bad_unknown_key.yaml:3: sampels: unknown key (did you mean 'samples'?)"));
  const std::string axis = load_error("bad_axis_not_in_scenario.yaml");
  EXPECT_THAT(axis, HasSubstr("bad_axis_not_in_scenario.yaml:4: vary[0].key: vary 'controller.q_thetaa' = 1"));
  EXPECT_THAT(axis, HasSubstr("unknown parameter of controller type 'lqr' (did you mean 'q_theta'?)"));
  EXPECT_THAT(load_error("bad_empty_values.yaml"),
              HasSubstr(":5: vary[0].values: expected a non-empty list of values, got an empty list"));
  EXPECT_THAT(load_error("bad_linspace_count.yaml"),
              HasSubstr(":5: vary[0].linspace.count: expected an integer from 1 to 1000000, got '0'"));
  EXPECT_THAT(load_error("bad_draws_without_samples.yaml"),
              HasSubstr(":4: vary[0].key: axis 'initial_state.theta' draws random values: the campaign needs samples"));
  EXPECT_THAT(load_error("bad_unknown_metric.yaml"),
              HasSubstr(":5: pass.metrics.theta_peak: unknown metric 'theta_peak'"));
  EXPECT_THAT(load_error("bad_unknown_status.yaml"),
              HasSubstr(":4: pass.status: unknown run status 'complete' (did you mean 'completed'?)"));
  EXPECT_THAT(load_error("bad_two_kinds.yaml"),
              HasSubstr(":4: vary[0].key: axis 'initial_state.theta' needs exactly one of values, linspace, logspace, "
                        "uniform, normal, lognormal, choice, search (found 2)"));
  EXPECT_THAT(load_error("bad_missing_base.yaml"), HasSubstr(":1: base: no scenario file at"));
  EXPECT_THAT(load_error("bad_alias_inside_itself.yaml"),
              HasSubstr(":4: vary[0].values[0].values[0]"));
  EXPECT_THAT(load_error("bad_alias_inside_itself.yaml"),
              HasSubstr("nested more than 64 levels deep (an alias inside the node it names?)"));
  EXPECT_THAT(load_error("bad_same_key_twice.yaml"),
              HasSubstr(":6: vary[1].key: axis 'initial_state.theta' is varied twice (first at "));
  EXPECT_THAT(load_error("bad_key_inside_another_axis.yaml"),
              HasSubstr(":6: vary[1].key: axis 'initial_state.theta' overlaps axis 'initial_state' (first at "));
  EXPECT_THAT(load_error("bad_keys_differ_in_case.yaml"),
              HasSubstr(":6: vary[1].key: axis 'model_overrides.links.Pole.mass' differs from axis "
                        "'model_overrides.links.pole.mass' ("));
  EXPECT_THAT(load_error("bad_grid_beyond_runs_limit.yaml"),
              HasSubstr(":8: vary[1].linspace: 1000000 values after axes making 1000000 grid points make more "
                        "than 100000000 runs"));
  EXPECT_THAT(load_error("bad_comma_at_the_start_of_a_line.yaml"),
              HasSubstr("bad_comma_at_the_start_of_a_line.yaml: malformed YAML: the parser makes no progress"));
  EXPECT_THAT(load_error("bad_name_with_a_newline.yaml"),
              HasSubstr("bad_name_with_a_newline.yaml:2: name: expected a name on one line, without control "
                        "characters; it holds a newline at byte 6 ($'sweep\\ntouch /tmp/pwned')"));
  EXPECT_THAT(load_error("bad_name_with_an_escape.yaml"),
              HasSubstr("bad_name_with_an_escape.yaml:2: name: expected a name on one line, without control "
                        "characters; it holds byte 0x1B at byte 7"));
  EXPECT_THAT(load_error("no_such_campaign.yaml"), HasSubstr("cannot open campaign file"));
}

// A null would reach a scenario key as "not given" and silently run its default; an infinite
// spread or a span beyond the double range would draw infinities. Each is refused at its line.
TEST(CampaignFile, NullAndInfiniteValuesAreRefusedAtTheirLine) {
  const std::string null = ": expected a value, got nothing (null): a null given to a scenario key silently becomes "
                           "the key's default";
  EXPECT_THAT(load_error("bad_null_axis_value.yaml"), HasSubstr("bad_null_axis_value.yaml:6: vary[0].values[1]" + null));
  EXPECT_THAT(load_error("bad_null_inside_a_mapping_value.yaml"),
              HasSubstr("bad_null_inside_a_mapping_value.yaml:7: vary[0].choice[0].x" + null));
  EXPECT_THAT(load_error("bad_null_compare_value.yaml"),
              HasSubstr("bad_null_compare_value.yaml:7: compare.controller.q_theta" + null));
  EXPECT_THAT(load_error("bad_null_samples.yaml"), HasSubstr("bad_null_samples.yaml:3: samples" + null));
  EXPECT_THAT(load_error("bad_infinite_std.yaml"),
              HasSubstr("bad_infinite_std.yaml:5: vary[0].normal.std: expected a finite positive number, got '.inf'"));
  EXPECT_THAT(load_error("bad_infinite_sigma.yaml"),
              HasSubstr(":5: vary[0].lognormal.sigma: expected a finite positive number, got '.inf'"));
  EXPECT_THAT(load_error("bad_infinite_mean.yaml"),
              HasSubstr(":5: vary[0].normal.mean: expected a finite number, got '-.inf'"));
  EXPECT_THAT(load_error("bad_normal_draws_beyond_double.yaml"),
              HasSubstr(":6: vary[0].normal.std: a draw reaches mean ± 8.7 std, beyond the range of a double (got "
                        "mean 1e+308, std 1e+307)"));
  EXPECT_THAT(load_error("bad_lognormal_draws_beyond_double.yaml"),
              HasSubstr(":5: vary[0].lognormal.sigma: a draw reaches exp(mu + 8.7 sigma), beyond the range of a "
                        "double (got mu 700, sigma 2)"));
  EXPECT_THAT(load_error("bad_uniform_span_beyond_double.yaml"),
              HasSubstr(":5: vary[0].uniform: high - low is beyond the range of a double"));
  EXPECT_THAT(load_error("bad_linspace_span_beyond_double.yaml"),
              HasSubstr(":5: vary[0].linspace: stop - start (1e+308 - -1e+308) is beyond the range of a double"));
}

// Criteria no run can meet, and compare configurations no varied value runs with, are refused at
// load, not discovered as a 0 % pass rate or every compare row invalid.
TEST(CampaignFile, CriteriaNoRunCanMeetAndComparesNoValueRunsWithAreRefused) {
  EXPECT_THAT(load_error("bad_pass_status_never_recorded.yaml"),
              HasSubstr(":5: pass.status: 'interrupted' is a status no campaign run is recorded with (an "
                        "interrupted run is run again on resume), so it can never pass; statuses a run is recorded "
                        "with: completed, fell, diverged, track_limit"));
  EXPECT_THAT(load_error("bad_pass_min_above_max.yaml"),
              HasSubstr(":5: pass.metrics.theta_rms: min must not exceed max (got min 0.2, max 0.1): no value can "
                        "meet both"));
  EXPECT_THAT(load_error("bad_pass_max_below_least.yaml"),
              HasSubstr(":6: pass.metrics.theta_peak_abs.max: metric 'theta_peak_abs' is never below 0 [rad] (max "
                        "|θ| over the run (includes θ₀)), so a max of -0.1 can never be met"));
  EXPECT_THAT(load_error("bad_pass_min_infinite.yaml"),
              HasSubstr(":5: pass.metrics.cart_x_final.min: a min of .inf can never be met"));
  EXPECT_THAT(load_error("bad_compare_overlaps_axis.yaml"),
              HasSubstr(":8: compare.controller: the compare key overlaps axis 'controller.q_theta' (" + kDir +
                        "bad_compare_overlaps_axis.yaml:5: vary[0].key): one would override the other in the compare "
                        "runs"));
  const std::string together = load_error("bad_compare_with_axis_value.yaml");
  EXPECT_THAT(together, HasSubstr(":5: vary[0].key: vary 'controller.q_theta' = 50 with the compare configuration (" +
                                  kDir + "bad_compare_with_axis_value.yaml:8: compare): "));
  EXPECT_THAT(together, HasSubstr("unknown parameter of controller type 'pd'"));
  const std::string model = load_error("bad_axis_value_names_a_missing_model.yaml");
  EXPECT_THAT(model, HasSubstr(":5: vary[0].key: vary 'model' = no_such_model.urdf on the base scenario: "));
  EXPECT_THAT(model, HasSubstr("model file not found"));
  EXPECT_THAT(load_error("bad_too_many_values_to_load.yaml"),
              HasSubstr(":5: vary[0].key: axis 'description': the campaign lists more than 1000 distinct values that "
                        "are not numbers; each is loaded with the base scenario when the campaign loads"));
}

TEST(CampaignFile, ReadsASearchAxisAndItsFixedPlan) {
  const Campaign c = load_campaign(kDir + "search_gain_lqr.yaml", {"plant.engine=analytic"});
  ASSERT_EQ(c.axes.size(), 2u);
  const CampaignAxis* search = c.search_axis();
  ASSERT_NE(search, nullptr);
  EXPECT_EQ(search->key, "actuator.gain");
  EXPECT_EQ(search->kind, AxisKind::search);
  EXPECT_EQ(axis_kind_name(*search), "search");
  EXPECT_EQ(axis_kind_name(c.axes[0]), "grid");
  EXPECT_DOUBLE_EQ(search->lower, 0.0);
  EXPECT_DOUBLE_EQ(search->upper, 1.0);
  EXPECT_DOUBLE_EQ(search->tolerance, 0.01);
  // 5 pre-scan values leave a quarter of the bracket; 5 halvings bring it to 1/128 < 1 %.
  EXPECT_EQ(c.runs_per_point(), 10);
  EXPECT_EQ(c.grid_points(), 2);
  EXPECT_EQ(c.runs(), 20);
}

TEST(CampaignFile, SearchAxisMistakesAreErrorsAtTheirLine) {
  EXPECT_THAT(load_error("bad_search_key_not_a_number.yaml"),
              HasSubstr(":4: vary[0].key: search 'plant.engine': expected a key that holds a number, but the base "
                        "scenario's is 'analytic', which a bisection cannot halve"));
  EXPECT_THAT(load_error("bad_search_lower_not_below_upper.yaml"),
              HasSubstr(":5: vary[0].search.upper: expected lower < upper, got lower 1, upper 1"));
  EXPECT_THAT(load_error("bad_search_tolerance_not_positive.yaml"),
              HasSubstr(":5: vary[0].search.tolerance: expected a tolerance > 0 and below the bracket's width 1 (the "
                        "final bracket's width, in the key's unit), got 0"));
  EXPECT_THAT(load_error("bad_search_tolerance_beyond_bracket.yaml"),
              HasSubstr(":5: vary[0].search.tolerance: expected a tolerance > 0 and below the bracket's width 1"));
  EXPECT_THAT(load_error("bad_search_tolerance_too_fine.yaml"),
              HasSubstr(":5: vary[0].search.tolerance: a tolerance of 1e-30 takes more than 64 halvings"));
  EXPECT_THAT(load_error("bad_two_search_axes.yaml"),
              HasSubstr(":6: vary[1].key: axis 'initial_state.theta' is a second search axis (the first is "
                        "'actuator.gain', " + kDir + "bad_two_search_axes.yaml:4: vary[0].key); a campaign searches "
                        "one key"));
  EXPECT_THAT(load_error("bad_search_with_compare.yaml"),
              HasSubstr(":7: compare: a campaign with a search axis ('actuator.gain', " + kDir +
                        "bad_search_with_compare.yaml:4: vary[0].key) cannot compare: each configuration's probes "
                        "follow its own outcomes"));
  EXPECT_THAT(load_error("bad_search_with_draws.yaml"),
              HasSubstr(":6: vary[1].key: axis 'initial_state.theta' draws random values, beside the search axis "
                        "'actuator.gain'"));
  EXPECT_THAT(load_error("bad_search_with_samples.yaml"),
              HasSubstr(":6: samples: a campaign with a search axis ('actuator.gain') runs its probes per grid point, "
                        "not samples"));
}

// Every bad_*.yaml of the fixtures has its expectation above, so a bad campaign cannot be added
// without the test of its message; the others are the good fixtures the other tests use.
TEST(CampaignFile, EveryBadFixtureHasItsTest) {
  std::ifstream source("tests/campaign/campaign_file_test.cc");
  const std::string text((std::istreambuf_iterator<char>(source)), std::istreambuf_iterator<char>());
  ASSERT_FALSE(text.empty());
  const std::set<std::string> good = {"grid_and_draws.yaml", "short_lqr_scenario.yaml", "search_gain_lqr.yaml",
                                     "every_distribution.yaml", "test_distribution.yaml"};
  for (const auto& entry : std::filesystem::directory_iterator(kDir)) {
    const std::string name = entry.path().filename().string();
    if (good.count(name) != 0) continue;
    EXPECT_EQ(name.rfind("bad_", 0), 0u) << kDir << name << ": a bad fixture's name starts with bad_";
    EXPECT_NE(text.find("load_error(\"" + name + "\")"), std::string::npos) << kDir << name << " has no test";
  }
}

}  // namespace
}  // namespace cartpole
