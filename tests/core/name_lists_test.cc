#include "cartpole/core/name_lists.h"

#include <gtest/gtest.h>

namespace cartpole {
namespace {

TEST(DidYouMean, EditDistance) {
  EXPECT_EQ(edit_distance("", ""), 0u);
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
  EXPECT_EQ(edit_distance("rate_hz", "rate_hzz"), 1u);
}

TEST(DidYouMean, SuggestsOnlyCloseNames) {
  EXPECT_EQ(did_you_mean("controler", {"controller", "model"}), " (did you mean 'controller'?)");
  EXPECT_EQ(did_you_mean("zzzzzz", {"controller", "model"}), "");
}

}  // namespace
}  // namespace cartpole
