#include "src/check/junit_xml.h"

#include <tinyxml2.h>

namespace cartpole {

std::string junit_xml(const CheckReport& report, const std::string& suite_name) {
  tinyxml2::XMLDocument document;
  document.InsertFirstChild(document.NewDeclaration());
  tinyxml2::XMLElement* suites = document.NewElement("testsuites");
  document.InsertEndChild(suites);
  tinyxml2::XMLElement* suite = suites->InsertNewChildElement("testsuite");
  suite->SetAttribute("name", suite_name.c_str());
  suite->SetAttribute("tests", static_cast<int>(report.rows.size()));
  suite->SetAttribute("failures", report.failures());
  suite->SetAttribute("errors", 0);
  for (const CheckRow& row : report.rows) {
    tinyxml2::XMLElement* testcase = suite->InsertNewChildElement("testcase");
    testcase->SetAttribute("classname", suite_name.c_str());
    testcase->SetAttribute("name", row.name.c_str());
    const std::string summary = "actual " + row.actual + ", expected " + row.expected + " " + row.tolerance;
    if (!row.pass) {
      tinyxml2::XMLElement* failure = testcase->InsertNewChildElement("failure");
      failure->SetAttribute("message", row.message.c_str());
      failure->SetText(summary.c_str());
    } else {
      testcase->InsertNewChildElement("system-out")->SetText(summary.c_str());
    }
  }
  tinyxml2::XMLPrinter printer;
  document.Print(&printer);
  return printer.CStr();
}

}  // namespace cartpole
