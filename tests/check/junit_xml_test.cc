#include "src/check/junit_xml.h"

#include <gtest/gtest.h>
#include <tinyxml2.h>

namespace cartpole {
namespace {

TEST(JunitXmlTest, OneTestcasePerRowAndAFailureElementPerFailedRow) {
  CheckReport report;
  report.rows.push_back({"status", "completed", "completed", "exact", std::nullopt, true, ""});
  report.rows.push_back({"theta_rms", "0.02", "0.01293", "±3 %", 18.0, false, "off by <0.007> & more"});
  const std::string xml = junit_xml(report, "golden.case1");

  tinyxml2::XMLDocument document;
  ASSERT_EQ(document.Parse(xml.c_str()), tinyxml2::XML_SUCCESS) << xml;
  const tinyxml2::XMLElement* suite = document.FirstChildElement("testsuites")->FirstChildElement("testsuite");
  ASSERT_NE(suite, nullptr);
  EXPECT_STREQ(suite->Attribute("name"), "golden.case1");
  EXPECT_EQ(suite->IntAttribute("tests"), 2);
  EXPECT_EQ(suite->IntAttribute("failures"), 1);
  const tinyxml2::XMLElement* first = suite->FirstChildElement("testcase");
  EXPECT_STREQ(first->Attribute("name"), "status");
  EXPECT_EQ(first->FirstChildElement("failure"), nullptr);
  const tinyxml2::XMLElement* second = first->NextSiblingElement("testcase");
  EXPECT_STREQ(second->Attribute("name"), "theta_rms");
  const tinyxml2::XMLElement* failure = second->FirstChildElement("failure");
  ASSERT_NE(failure, nullptr);
  EXPECT_STREQ(failure->Attribute("message"), "off by <0.007> & more");  // escaped and read back intact
}

}  // namespace
}  // namespace cartpole
