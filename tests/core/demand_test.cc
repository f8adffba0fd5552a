// CARTPOLE_DEMAND stays on whatever the build type: this file is compiled with NDEBUG defined
// (the release presets define it; it is forced here for the others), the setting under which
// assert() would check nothing.
#ifndef NDEBUG
#define NDEBUG
#endif

#include "src/core/demand.h"

#include <gtest/gtest.h>

#include <csignal>

namespace cartpole {
namespace {

TEST(DemandDeathTest, FailedDemandPrintsTheConditionAndItsPlaceThenAborts) {
  const int nodes = 3;
  EXPECT_DEATH(CARTPOLE_DEMAND(nodes == 4),
               "cartpole: internal invariant failed: nodes == 4 at [^\n]*tests/core/demand_test\\.cc:[0-9]+");
}

TEST(DemandDeathTest, FailureEndsTheProcessWithSigabrt) {
  EXPECT_EXIT(CARTPOLE_DEMAND(1 + 1 == 3), ::testing::KilledBySignal(SIGABRT), "1 \\+ 1 == 3");
}

TEST(Demand, HoldingConditionIsEvaluatedOnceAndContinues) {
  int evaluations = 0;
  CARTPOLE_DEMAND(++evaluations == 1);
  EXPECT_EQ(evaluations, 1);
}

TEST(Demand, IsOneStatementInsideAnUnbracedIf) {
  // The do-while form: `if (a) CARTPOLE_DEMAND(b); else ...` keeps its else.
  bool took_else = false;
  if (false)
    CARTPOLE_DEMAND(false);
  else
    took_else = true;
  EXPECT_TRUE(took_else);
}

}  // namespace
}  // namespace cartpole
