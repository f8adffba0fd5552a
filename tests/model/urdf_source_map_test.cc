#include "src/model/urdf_source_map.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "cartpole/core/error.h"

namespace cartpole {
namespace {

const char* const kXml = R"(<?xml version="1.0"?>
<robot name="r">
  <link name="cart">
    <inertial>
      <mass value="abc"/>
    </inertial>
  </link>
  <joint name="hinge" type="continuous">
    <axis xyz="0 0 0"/>
  </joint>
</robot>
)";

TEST(UrdfSourceMap, MapsLinksJointsAndSubElementsToLines) {
  const UrdfSourceMap map = UrdfSourceMap::scan("x.urdf", kXml);
  EXPECT_EQ(map.robot_name(), "r");
  ASSERT_EQ(map.entities().size(), 2u);
  EXPECT_EQ(map.line_of("link", "cart"), 3);
  EXPECT_EQ(map.line_of("link", "cart", "inertial/mass"), 5);
  EXPECT_EQ(map.line_of("joint", "hinge", "axis"), 9);
  EXPECT_EQ(map.line_of("joint", "hinge", "limit"), 8);  // absent: falls back to the joint
  EXPECT_EQ(map.line_of("joint", "nope"), 0);
}

TEST(UrdfSourceMap, KeepsRawAttributeText) {
  const UrdfSourceMap map = UrdfSourceMap::scan("x.urdf", kXml);
  const SourceEntity* cart = map.find("link", "cart");
  ASSERT_NE(cart, nullptr);
  const SourceElement* mass = cart->find_child("inertial/mass");
  ASSERT_NE(mass, nullptr);
  ASSERT_NE(mass->attribute("value"), nullptr);
  EXPECT_EQ(*mass->attribute("value"), "abc");
  EXPECT_EQ(mass->attribute("unit"), nullptr);
  const SourceEntity* hinge = map.find("joint", "hinge");
  ASSERT_NE(hinge, nullptr);
  EXPECT_EQ(*hinge->element.attribute("type"), "continuous");
}

TEST(UrdfSourceMap, LocationOmitsAnUnknownLine) {
  const UrdfSourceMap map = UrdfSourceMap::scan("models/x.urdf", kXml);
  EXPECT_EQ(map.at(23, "joint 'hinge'").text(), "models/x.urdf:23: joint 'hinge'");
  EXPECT_EQ(map.at(0).text(), "models/x.urdf");
  EXPECT_EQ(map.at(0, "link 'cart'").text(), "models/x.urdf: link 'cart'");
}

TEST(UrdfSourceMap, MalformedXmlNamesTheLineOfTheUnclosedElement) {
  try {
    UrdfSourceMap::scan("bad.urdf", "<robot name=\"r\">\n  <link name=\"a\">\n</robot>\n");
    FAIL() << "malformed XML was accepted";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), ::testing::StartsWith("bad.urdf:2: malformed XML: "));
  }
}

}  // namespace
}  // namespace cartpole
