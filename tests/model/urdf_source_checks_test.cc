#include "src/model/urdf_source_checks.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "cartpole/core/error.h"

namespace cartpole {
namespace {

using ::testing::ElementsAre;

TEST(ParseFiniteNumbers, AcceptsExactlyTheRequestedCount) {
  EXPECT_THAT(*parse_finite_numbers(" 1\t-2.5  3e-3 ", 3), ElementsAre(1.0, -2.5, 3e-3));
  EXPECT_THAT(*parse_finite_numbers("+0.25", 1), ElementsAre(0.25));
  EXPECT_FALSE(parse_finite_numbers("1 0", 3));
  EXPECT_FALSE(parse_finite_numbers("1 0 0 0", 3));
  EXPECT_FALSE(parse_finite_numbers("", 1));
}

TEST(ParseFiniteNumbers, RefusesWhatUrdfdomWouldReadAsZeroOrNonFinite) {
  for (const char* text : {"abc", "nan", "NaN", "inf", "-inf", "1.5x", "1,5", "0x1p3"}) {
    EXPECT_FALSE(parse_finite_numbers(text, 1)) << text;
  }
}

void expect_check_error(const std::string& xml, const std::string& fragment) {
  const UrdfSourceMap map = UrdfSourceMap::scan("t.urdf", xml);
  try {
    check_urdf_source(map);
    ADD_FAILURE() << "no error for: " << xml;
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr(fragment));
  }
}

TEST(CheckUrdfSource, RefusesNonNumericOriginAndColour) {
  expect_check_error(
      "<robot name=\"r\">\n<link name=\"a\"><visual><origin xyz=\"0 0 zero\"/></visual></link>\n</robot>",
      "t.urdf:2: link 'a': <visual/origin xyz> must be 3 finite numbers (got '0 0 zero')");
  expect_check_error("<robot name=\"r\">\n<material name=\"m\"><color rgba=\"1 0 0\"/></material>\n</robot>",
                     "t.urdf:2: material 'm': <color rgba> must be 4 finite numbers (got '1 0 0')");
}

TEST(CheckUrdfSource, RefusesUnnamedLinksAndJointsWithoutType) {
  expect_check_error("<robot name=\"r\">\n<link/>\n</robot>",
                     "t.urdf:2: <link> needs a non-empty name attribute");
  expect_check_error("<robot name=\"r\">\n<link name=\"a\"/>\n<joint name=\"j\"/>\n</robot>",
                     "t.urdf:3: joint 'j': missing type attribute");
}

TEST(CheckUrdfSource, RefusesRevoluteWithoutUpperLimit) {
  expect_check_error(
      "<robot name=\"r\"><link name=\"a\"/><link name=\"b\"/>\n<joint name=\"j\" type=\"revolute\">"
      "<parent link=\"a\"/><child link=\"b\"/>\n<limit lower=\"-1\" effort=\"1\" velocity=\"1\"/>"
      "</joint></robot>",
      "t.urdf:3: joint 'j': <limit> needs upper (rad), found none");
}

TEST(CheckUrdfSource, AcceptsTheBundledModels) {
  for (const std::string path :
       {"models/cartpole.urdf", "models/cartpole_track_2m.urdf", "models/cartpole_variant.urdf"}) {
    std::ifstream in(path);
    ASSERT_TRUE(in) << path;
    std::ostringstream text;
    text << in.rdbuf();
    EXPECT_NO_THROW(check_urdf_source(UrdfSourceMap::scan(path, text.str()))) << path;
  }
}

}  // namespace
}  // namespace cartpole
