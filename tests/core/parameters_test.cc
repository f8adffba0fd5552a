// The field-table mechanism (cartpole/core/parameters.h) through a ParameterList: a table reads
// its fields, states their defaults and ranges, and refuses bad values at their key.
#include "cartpole/core/parameters.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

namespace cartpole {
namespace {

using ::testing::HasSubstr;

enum class Mode { slow, fast };

struct Settings {
  double gain = 2.0;
  double limit = 0.0;
  Mode mode = Mode::fast;
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();
  std::string link = "pole";
};

const FieldTable<Settings>& settings_table() {
  static const FieldTable<Settings> table(
      {number_field("gain", "1", &Settings::gain, "loop gain", FieldRange{Domain::positive, true, 0.5, 4.0, "why not"}),
       number_field("limit", "N", &Settings::limit, "force limit", FieldRange{.domain = Domain::non_negative},
                    Presence::required),
       choice_field<Settings, Mode>("mode", &Settings::mode, {{"slow", Mode::slow}, {"fast", Mode::fast}}, "speed"),
       vector3_field("axis", "1", &Settings::axis, "direction"), text_field("link", &Settings::link, "a link")});
  return table;
}

std::string error_of(std::vector<Parameter> parameters) {
  ParameterList list(std::move(parameters), "plant");
  try {
    settings_table().read(list);
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

TEST(FieldTable, StatesEachFieldsDefaultRangeAndPresence) {
  const std::vector<FieldInfo> infos = settings_table().infos();
  ASSERT_EQ(infos.size(), 5u);
  EXPECT_EQ(infos[0].default_text, "2");
  EXPECT_EQ(infos[0].range, "0.5 to 4");
  EXPECT_FALSE(infos[1].default_text.has_value());  // required
  EXPECT_EQ(infos[1].range, ">= 0");
  EXPECT_EQ(infos[2].default_text, "fast");
  EXPECT_EQ(infos[2].range, "slow | fast");
  EXPECT_EQ(infos[3].default_text, "[1, 0, 0]");
  EXPECT_EQ(infos[4].default_text, "pole");
}

TEST(FieldTable, ReadsGivenValuesAndKeepsDefaultsOfTheOthers) {
  ParameterList list({{"limit", "12.5", ""}, {"mode", "slow", ""}, {"axis", "0, 0, -1", ""}}, "plant");
  const Settings s = settings_table().read(list);
  EXPECT_EQ(s.gain, 2.0);
  EXPECT_EQ(s.limit, 12.5);
  EXPECT_EQ(s.mode, Mode::slow);
  EXPECT_EQ(s.axis, Eigen::Vector3d(0, 0, -1));
  EXPECT_EQ(s.link, "pole");
  EXPECT_NO_THROW(list.finish(settings_table().names()));
}

TEST(FieldTable, NumbersReadAsInYamlIncludingInfinity) {
  ParameterList list({{"limit", ".inf", ""}}, "plant");
  EXPECT_TRUE(std::isinf(settings_table().read(list).limit));
}

TEST(FieldTable, RefusesBadValuesNamingTheKeyWhatWasExpectedAndWhatWasFound) {
  EXPECT_EQ(error_of({}), "plant.limit: required: expected a non-negative number [N], got nothing");
  EXPECT_EQ(error_of({{"limit", "-1", ""}}), "plant.limit: expected a non-negative number [N], got '-1'");
  EXPECT_EQ(error_of({{"limit", "1", ""}, {"gain", "9", ""}}), "plant.gain: expected 0.5 to 4 [1] (why not), got 9");
  EXPECT_EQ(error_of({{"limit", "1", ""}, {"gain", ".inf", ""}}),
            "plant.gain: expected a finite number [1], got '.inf'");
  EXPECT_EQ(error_of({{"limit", "1", ""}, {"mode", "fats", ""}}),
            "plant.mode: expected one of slow | fast, got 'fats' (did you mean 'fast'?)");
  EXPECT_EQ(error_of({{"limit", "1", ""}, {"axis", "1, 2", ""}}),
            "plant.axis: expected 3 numbers separated by ',' or blanks [1], got '1, 2'");
}

TEST(FieldTable, AnErrorIsAtTheParametersOwnLocationWhenItHasOne) {
  SourceLocation where{"rig.yaml", 7, 3, "plant.limit", ""};
  EXPECT_EQ(error_of({{"limit", "abc", "", where}}), "rig.yaml:7:3: plant.limit: expected a non-negative number [N], got 'abc'");
}

TEST(ParameterList, FinishRefusesAParameterNoFieldRead) {
  ParameterList list({{"limit", "1", ""}, {"gian", "3", ""}}, "plant");
  settings_table().read(list);
  try {
    list.finish(settings_table().names());
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("plant.gian: unknown field (did you mean 'gain'?); known: gain, limit"));
  }
}

}  // namespace
}  // namespace cartpole
