// What a varied value is stored as in the runs table: numbers as numbers (so SQL orders them as
// numbers), lists and mappings as JSON, everything else as the YAML text it is.
#include "src/campaign/stored_axis_value.h"

#include <gtest/gtest.h>

namespace cartpole {
namespace {

using Type = StoredAxisValue::Type;

TEST(StoredAxisValue, IntegersAndDecimalNumbersAreNumbers) {
  EXPECT_EQ(stored_axis_value("200").type, Type::integer);
  EXPECT_EQ(stored_axis_value("-3").integer, -3);
  EXPECT_EQ(stored_axis_value("+7").integer, 7);
  for (const char* text : {"0.25", "-0.04", "1e-3", "1.0E+2", ".5", "5.", "0.10"}) {
    EXPECT_EQ(stored_axis_value(text).type, Type::real) << text;
  }
  EXPECT_EQ(stored_axis_value("0.10").real, 0.1);
  EXPECT_EQ(stored_axis_value("1e-3").real, 1e-3);
  // Beyond 64 bits: still a number, as a REAL.
  EXPECT_EQ(stored_axis_value("123456789012345678901234567890").type, Type::real);
}

TEST(StoredAxisValue, WhatIsNotADecimalNumberStaysText) {
  for (const char* text : {"lqr", "true", ".inf", "-.inf", ".nan", "0x10", "1_000", "1e", "-", "", "1e999", "1.2.3"}) {
    const StoredAxisValue v = stored_axis_value(text);
    EXPECT_EQ(v.type, Type::text) << text;
    EXPECT_EQ(v.text, text);
  }
}

TEST(StoredAxisValue, ListsAndMappingsAreJson) {
  EXPECT_EQ(stored_axis_value("[0, 0, 0.25]").text, "[0,0,0.25]");
  EXPECT_EQ(stored_axis_value("{type: lqr, rate_hz: 500}").text, R"({"type":"lqr","rate_hz":500})");
  EXPECT_EQ(stored_axis_value(R"([true, ~, "5", x])").text, R"([true,null,"5","x"])");  // a quoted 5 is a string
  EXPECT_EQ(stored_axis_value("[0, 0, 0.25]").type, Type::text);
}

TEST(StoredAxisValue, DescriptionsNameTheSqlType) {
  EXPECT_EQ(stored_axis_value("0.25").description(), "0.25 (REAL)");
  EXPECT_EQ(stored_axis_value("3").description(), "3 (INTEGER)");
  EXPECT_EQ(stored_axis_value("lqr").description(), "'lqr' (TEXT)");
}

}  // namespace
}  // namespace cartpole
