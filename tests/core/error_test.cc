#include "cartpole/core/error.h"

#include <gtest/gtest.h>

#include "cartpole/core/name_lists.h"

namespace cartpole {
namespace {

TEST(SourceLocation, RendersTheKnownPartsOnly) {
  EXPECT_EQ((SourceLocation{"s.yaml", 12, 0, "controller.rate_hz", ""}.text()), "s.yaml:12: controller.rate_hz");
  EXPECT_EQ((SourceLocation{"s.yaml", 3, 7, "", ""}.text()), "s.yaml:3:7");
  EXPECT_EQ((SourceLocation{"s.yaml", 0, 7, "", ""}.text()), "s.yaml");  // a column needs its line
  EXPECT_EQ((SourceLocation{"s.yaml", 0, 0, "--set plant.dt", ""}.text()), "s.yaml: --set plant.dt");
  EXPECT_EQ((SourceLocation{"s.yaml", 0, 0, "disturbances[0].kind", "--set disturbances"}.text()),
            "s.yaml: --set disturbances: disturbances[0].kind");
  EXPECT_EQ((SourceLocation{"", 0, 0, "--workers", ""}.text()), "--workers");
  EXPECT_EQ(SourceLocation{}.text(), "");
}

// The texts the tool printed before errors carried their parts: tests and users compare them.
TEST(Error, TextIsTheLocationThenTheMessageAsBefore) {
  const Error located(SourceLocation{"scenarios/x.yaml", 12, 0, "controller.rate_hz", ""},
                      "expected a positive number [Hz], got 'abc'");
  EXPECT_STREQ(located.what(), "scenarios/x.yaml:12: controller.rate_hz: expected a positive number [Hz], got 'abc'");
  EXPECT_EQ(located.message(), "expected a positive number [Hz], got 'abc'");
  EXPECT_EQ(located.hint(), "");
  ASSERT_TRUE(located.location());
  EXPECT_EQ(located.location()->line, 12);

  const Error malformed(SourceLocation{"s.yaml", 3, 5, "", ""}, "malformed YAML: end of map not found");
  EXPECT_STREQ(malformed.what(), "s.yaml:3:5: malformed YAML: end of map not found");

  const Error whole_file(SourceLocation{"s.yaml", 0, 0, "", ""}, "expected a mapping of scenario keys at the top, got 'x'");
  EXPECT_STREQ(whole_file.what(), "s.yaml: expected a mapping of scenario keys at the top, got 'x'");

  const Error urdf(SourceLocation{"models/x.urdf", 23, 0, "joint 'hinge'", ""}, "axis must be non-zero (got 0 0 0)");
  EXPECT_STREQ(urdf.what(), "models/x.urdf:23: joint 'hinge': axis must be non-zero (got 0 0 0)");
}

TEST(Error, TheHintSitsInParenthesesWhereTheSentencePutsIt) {
  const std::vector<std::string> keys = {"type", "rate_hz"};
  const Error e(SourceLocation{"s.yaml", 4, 0, "controller.rate_hs", ""}, "unknown key", did_you_mean_hint("rate_hs", keys),
                "; known keys here: type, rate_hz");
  EXPECT_STREQ(e.what(),
               ("s.yaml:4: controller.rate_hs: unknown key" + did_you_mean("rate_hs", keys) + "; known keys here: type, rate_hz").c_str());
  EXPECT_EQ(e.hint(), "did you mean 'rate_hz'?");
  EXPECT_EQ(e.message(), "unknown key");
  EXPECT_EQ(e.text_after_location(), "unknown key (did you mean 'rate_hz'?); known keys here: type, rate_hz");

  const Error no_hint(SourceLocation{"", 0, 0, "--fast", ""}, "not an option of 'cartpole run'", "", " (cartpole run --help)");
  EXPECT_STREQ(no_hint.what(), "--fast: not an option of 'cartpole run' (cartpole run --help)");
}

TEST(Error, AnUnlocatedErrorIsItsText) {
  const Error e("x.yaml:3: something");
  EXPECT_STREQ(e.what(), "x.yaml:3: something");
  EXPECT_FALSE(e.location());
  EXPECT_EQ(e.message(), "x.yaml:3: something");
  EXPECT_EQ(e.text_after_location(), "x.yaml:3: something");
}

// A controller field's error ("controller.k1: ...") said at the scenario line that set it.
TEST(Error, AtRestatesTheSameMessageAtAnotherPlace) {
  const Error field(SourceLocation{"", 0, 0, "controller.k1", ""}, "expected a real number, got 'x'");
  EXPECT_STREQ(field.what(), "controller.k1: expected a real number, got 'x'");
  const SourceLocation line{"s.yaml", 9, 0, "controller.gains", ""};
  const Error moved = field.at(line.with_key(field.location()->key));
  EXPECT_STREQ(moved.what(), "s.yaml:9: controller.k1: expected a real number, got 'x'");
  EXPECT_EQ(moved.location()->line, 9);
  EXPECT_EQ(moved.message(), field.message());
  const Error unlocated("something odd");
  EXPECT_STREQ(unlocated.at(line.with_key("")).what(), "s.yaml:9: something odd");
}

}  // namespace
}  // namespace cartpole
