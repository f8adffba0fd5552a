#include "src/core/pass_fail_scan.h"

#include <gtest/gtest.h>

namespace cartpole {
namespace {

TEST(PassFailScan, ClassifiesEndsAlikeAlternationAndOneChange) {
  EXPECT_EQ(classify_scan({true, false, true}).verdict, ScanVerdict::both_pass);
  EXPECT_EQ(classify_scan({false, true, false}).verdict, ScanVerdict::both_fail);
  EXPECT_EQ(classify_scan({true, false, true, false}).verdict, ScanVerdict::not_monotone);
  const ScanClassification once = classify_scan({true, true, true, false, false});
  EXPECT_EQ(once.verdict, ScanVerdict::bracketed);
  EXPECT_EQ(once.change_at, 2u);
  EXPECT_EQ(classify_scan({false, true}).change_at, 0u);
}

}  // namespace
}  // namespace cartpole
