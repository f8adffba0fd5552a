// Scenario, campaign and model errors carry where they point as data (file, line, key), beside
// the text that renders it: what `--error-format json` prints and editors jump to.
#include <gtest/gtest.h>

#include <string>

#include "cartpole/campaign/campaign_file.h"
#include "cartpole/core/error.h"
#include "cartpole/model/urdf_loader.h"
#include "cartpole/scenario/compiled_scenario.h"
#include "src/scenario/scenario.h"

namespace cartpole {
namespace {

template <typename Load>
Error error_of(Load load) {
  try {
    load();
  } catch (const Error& e) {
    return e;
  }
  ADD_FAILURE() << "no error";
  return Error("no error");
}

void expect_location(const Error& e, const std::string& file, int line, const std::string& key) {
  ASSERT_TRUE(e.location()) << e.what();
  EXPECT_EQ(e.location()->file, file) << e.what();
  EXPECT_EQ(e.location()->line, line) << e.what();
  EXPECT_EQ(e.location()->key, key) << e.what();
  // The text is rendered from the same parts.
  EXPECT_EQ(std::string(e.what()), e.location()->text() + ": " + e.text_after_location());
}

TEST(LocatedErrors, AScenarioFieldNamesItsFileLineAndKey) {
  const std::string file = "tests/data/scenarios/invalid_controller_parameter.yaml";
  const Error e = error_of([&] { compile_scenario(file); });
  expect_location(e, file, 4, "controller.ghat_min");
  EXPECT_EQ(e.message(), "must be finite and > 0 [N^-1 rad/s^2] (got -1)");
}

TEST(LocatedErrors, AScenarioErrorInTheReaderItselfToo) {
  const std::string file = "tests/data/scenarios/duration_not_a_number.yaml";
  const Error e = error_of([&] { compile_scenario(file); });
  ASSERT_TRUE(e.location()) << e.what();
  EXPECT_EQ(e.location()->file, file);
  EXPECT_GT(e.location()->line, 0);
  EXPECT_EQ(e.location()->key, "duration");
}

TEST(LocatedErrors, AValueFromTheCommandLineNamesItsSetKey) {
  const Error e = error_of([] { compile_scenario("scenarios/lqr_balance.yaml", {"controller.rate_hz=abc"}); });
  expect_location(e, "scenarios/lqr_balance.yaml", 0, "--set controller.rate_hz");
}

TEST(LocatedErrors, AnUnknownScenarioKeyCarriesItsHint) {
  const Error e = error_of([] { compile_scenario("scenarios/lqr_balance.yaml", {"controller.rate_hx=5"}); });
  EXPECT_EQ(e.hint(), "did you mean 'rate_hz'?") << e.what();
  ASSERT_TRUE(e.location());
  EXPECT_EQ(e.location()->key, "--set controller.rate_hx");
}

TEST(LocatedErrors, ACampaignKeyNamesItsFileLineAndKey) {
  const std::string file = "tests/data/campaigns/bad_unknown_key.yaml";
  const Error e = error_of([&] { load_campaign(file); });
  expect_location(e, file, 3, "sampels");
  EXPECT_EQ(e.hint(), "did you mean 'samples'?");
}

TEST(LocatedErrors, AUrdfElementNamesItsFileLineAndElement) {
  const std::string file = "tests/data/urdf/zero_axis.urdf";
  const Error e = error_of([&] { load_model(file); });
  expect_location(e, file, 27, "joint 'hinge'");
  EXPECT_EQ(e.message(), "axis must be non-zero (got 0 0 0)");
}

TEST(LocatedErrors, MalformedYamlNamesItsColumn) {
  const std::string file = "tests/data/scenarios/malformed_yaml.yaml";
  const Error e = error_of([&] { compile_scenario(file); });
  ASSERT_TRUE(e.location()) << e.what();
  EXPECT_EQ(e.location()->line, 5);
  EXPECT_EQ(e.location()->column, 6);
  EXPECT_EQ(e.location()->key, "");
}

}  // namespace
}  // namespace cartpole
