#include "cartpole/controllers/config_field.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace cartpole {
namespace {

using ::testing::HasSubstr;

// The error text for a call, or "" if it did not throw.
template <class F>
std::string error_of(F&& call) {
  try {
    call();
  } catch (const Error& error) {
    return error.what();
  }
  return "";
}

TEST(ConfigField, ParsesRealsStrictly) {
  EXPECT_EQ(parse_real_field("k1", " 12.5 "), 12.5);
  EXPECT_EQ(parse_real_field("k1", "-1e-3"), -1e-3);
  EXPECT_THAT(error_of([] { parse_real_field("k1", "12abc"); }),
              HasSubstr("controller.k1: expected a real number, got '12abc'"));
  EXPECT_THAT(error_of([] { parse_real_field("k1", ""); }), HasSubstr("controller.k1"));
}

TEST(ConfigField, ParsesIntegersBoolsAndLists) {
  EXPECT_EQ(parse_integer_field("rbf_nodes", "7"), 7);
  EXPECT_THAT(error_of([] { parse_integer_field("rbf_nodes", "7.5"); }),
              HasSubstr("controller.rbf_nodes: expected an integer, got '7.5'"));
  EXPECT_TRUE(parse_bool_field("ghat_clamp", "true"));
  EXPECT_FALSE(parse_bool_field("ghat_clamp", " false"));
  EXPECT_THAT(error_of([] { parse_bool_field("ghat_clamp", "yes"); }),
              HasSubstr("controller.ghat_clamp: expected true or false, got 'yes'"));
  EXPECT_EQ(parse_name_list_field("rbf_inputs", "theta, theta_dot"),
            (std::vector<std::string>{"theta", "theta_dot"}));
  EXPECT_THAT(error_of([] { parse_name_list_field("rbf_inputs", "theta,,theta_dot"); }),
              HasSubstr("controller.rbf_inputs"));
}

TEST(ConfigField, ParsesMatricesAndFormatsThemBack) {
  const auto rows = parse_matrix_field("rbf_centres", "-1, -1; 0.5 0.5;0,0");
  EXPECT_EQ(rows, (std::vector<std::vector<double>>{{-1, -1}, {0.5, 0.5}, {0, 0}}));
  EXPECT_EQ(parse_matrix_field("rbf_centres", format_matrix(rows)), rows);
  EXPECT_THAT(error_of([] { parse_matrix_field("rbf_centres", "1, 2;"); }),
              HasSubstr("controller.rbf_centres: expected rows of numbers"));
  EXPECT_THAT(error_of([] { parse_matrix_field("rbf_centres", "1, x"); }),
              HasSubstr("controller.rbf_centres: expected a real number, got 'x'"));
}

TEST(ConfigField, FormatsRealsForAnExactRoundTrip) {
  for (double value : {0.1, 1.0 / 3.0, -2.5e-300, 43.40260001}) {
    EXPECT_EQ(parse_real_field("x", format_real(value)), value);
  }
}

TEST(ConfigField, RangeChecksNameFieldUnitAndValue) {
  EXPECT_NO_THROW(require_positive("ghat_min", 1.0, "N^-1 rad/s^2"));
  EXPECT_THAT(error_of([] { require_positive("ghat_min", 0.0, "N^-1 rad/s^2"); }),
              HasSubstr("controller.ghat_min: must be finite and > 0 [N^-1 rad/s^2] (got 0)"));
  EXPECT_THAT(error_of([] { require_finite("k1", std::nan(""), "1/s"); }),
              HasSubstr("controller.k1: must be a finite number [1/s] (got nan)"));
  EXPECT_THAT(error_of([] { require_non_negative("q_x", -1.0, "1/m^2"); }),
              HasSubstr("controller.q_x: must be finite and >= 0"));
  EXPECT_THAT(error_of([] { require_positive("dt", std::numeric_limits<double>::infinity(), "s"); }),
              HasSubstr("controller.dt"));
}

}  // namespace
}  // namespace cartpole
