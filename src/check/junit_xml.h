// JUnit XML of a golden check, for CI dashboards: one <testsuite> named after the golden, one
// <testcase> per row (scenario, status, each metric), a <failure> with the row's reason on a fail.
#pragma once

#include <string>

#include "src/check/golden_check.h"

namespace cartpole {

std::string junit_xml(const CheckReport& report, const std::string& suite_name);

}  // namespace cartpole
