#include "src/model/urdfdom_parse.h"

#include <console_bridge/console.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace cartpole {
namespace {

const char* const kNonNumericMass = R"(<robot name="r">
  <link name="a"><inertial><mass value="abc"/>
    <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
</robot>)";

TEST(UrdfdomParse, ModelWithLoggedErrorIsNotOk) {
  // urdfdom returns a model (mass read as 0) and only logs the problem.
  const UrdfdomParse parsed = parse_with_urdfdom(kNonNumericMass);
  EXPECT_NE(parsed.model, nullptr);
  EXPECT_FALSE(parsed.ok());
  EXPECT_THAT(parsed.errors, ::testing::Contains(::testing::HasSubstr("mass [abc]")));
}

TEST(UrdfdomParse, MessagesDoNotReachStderr) {
  ::testing::internal::CaptureStderr();
  ::testing::internal::CaptureStdout();
  const UrdfdomParse parsed = parse_with_urdfdom("<robot name=\"r\"><link name=\"a\"></robot>");
  EXPECT_EQ(::testing::internal::GetCapturedStdout(), "");
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
  EXPECT_EQ(parsed.model, nullptr);
  EXPECT_FALSE(parsed.errors.empty());
}

TEST(UrdfdomParse, GoodModelIsOk) {
  const UrdfdomParse parsed = parse_with_urdfdom("<robot name=\"r\"><link name=\"a\"/></robot>");
  EXPECT_TRUE(parsed.ok());
  EXPECT_EQ(parsed.model->getName(), "r");
}

class RecordingHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel, const char*, int) override {
    messages.push_back(text);
  }
  std::vector<std::string> messages;
};

TEST(UrdfdomParse, RestoresThePreviousOutputHandler) {
  RecordingHandler mine;
  console_bridge::useOutputHandler(&mine);
  parse_with_urdfdom(kNonNumericMass);
  EXPECT_TRUE(mine.messages.empty());  // captured, not passed on
  CONSOLE_BRIDGE_logError("after the parse");
  EXPECT_THAT(mine.messages, ::testing::ElementsAre("after the parse"));
  // No slot may still point at the parser's destroyed handler.
  console_bridge::restorePreviousOutputHandler();
  EXPECT_EQ(console_bridge::getOutputHandler(), &mine);
  console_bridge::noOutputHandler();
}

}  // namespace
}  // namespace cartpole
