#include "src/core/utf8.h"

#include <gtest/gtest.h>

#include <string>

namespace cartpole {
namespace {

TEST(FirstInvalidUtf8, AcceptsAsciiAndWellFormedSequences) {
  EXPECT_EQ(first_invalid_utf8(""), std::nullopt);
  EXPECT_EQ(first_invalid_utf8("theta [rad]"), std::nullopt);
  EXPECT_EQ(first_invalid_utf8("\xC2\xB1 \xCE\xB8 \xE2\x80\x94 \xF0\x9F\x98\x80"), std::nullopt);  // ± θ — 😀
  EXPECT_EQ(first_invalid_utf8("\xF4\x8F\xBF\xBF"), std::nullopt);  // U+10FFFF, the last code point
}

TEST(FirstInvalidUtf8, FindsTheFirstBadByte) {
  EXPECT_EQ(first_invalid_utf8("caf\xE9"), 3u);                // Latin-1 é
  EXPECT_EQ(first_invalid_utf8("ab\xFF\xFE"), 2u);             // never in UTF-8
  EXPECT_EQ(first_invalid_utf8("\x80"), 0u);                   // a continuation byte alone
  EXPECT_EQ(first_invalid_utf8("x\xC3"), 1u);                  // cut short at the end
  EXPECT_EQ(first_invalid_utf8("\xC0\xAF"), 0u);               // overlong '/'
  EXPECT_EQ(first_invalid_utf8("\xE0\x80\xAF"), 0u);           // overlong, three bytes
  EXPECT_EQ(first_invalid_utf8("\xED\xA0\x80"), 0u);           // a UTF-16 surrogate
  EXPECT_EQ(first_invalid_utf8("ok \xF4\x90\x80\x80"), 3u);    // past U+10FFFF
  EXPECT_EQ(first_invalid_utf8("\xE2\x80" "A"), 0u);           // a bad continuation
}

TEST(DescribeTextPosition, CountsLinesAndColumnsFromOne) {
  const std::string text = "name: a\nlabel: caf\xE9\n";
  EXPECT_EQ(describe_text_position(text, *first_invalid_utf8(text)), "line 2, column 11 (byte 0xE9)");
  EXPECT_EQ(describe_text_position("\xFF", 0), "line 1, column 1 (byte 0xFF)");
}

}  // namespace
}  // namespace cartpole
