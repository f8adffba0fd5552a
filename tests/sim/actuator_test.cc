#include "cartpole/sim/actuator.h"

#include <gtest/gtest.h>

namespace cartpole {
namespace {

TEST(Actuator, PassesTheCommandWithoutLimits) {
  Actuator a(ActuatorConfig{});
  EXPECT_EQ(a.apply(43.4, 1e-3), 43.4);
  EXPECT_FALSE(a.limiting());
}

TEST(Actuator, Saturates) {
  ActuatorConfig config;
  config.force_limit = 10.0;
  Actuator a(config);
  EXPECT_EQ(a.apply(43.4, 1e-3), 10.0);
  EXPECT_TRUE(a.limiting());
  EXPECT_EQ(a.apply(-43.4, 1e-3), -10.0);
  EXPECT_EQ(a.apply(3.0, 1e-3), 3.0);
  EXPECT_FALSE(a.limiting());
}

TEST(Actuator, RateLimits) {
  ActuatorConfig config;
  config.rate_limit = 1000.0;  // N/s: 1 N per 1 ms step
  Actuator a(config);
  EXPECT_DOUBLE_EQ(a.apply(5.0, 1e-3), 1.0);
  EXPECT_DOUBLE_EQ(a.apply(5.0, 1e-3), 2.0);
  EXPECT_TRUE(a.limiting());
  EXPECT_DOUBLE_EQ(a.apply(2.5, 1e-3), 2.5);
  EXPECT_FALSE(a.limiting());
}

TEST(Actuator, ScalesTheCommandByItsGainBeforeTheLimits) {
  ActuatorConfig config;
  config.gain = 0.5;
  config.force_limit = 10.0;
  Actuator a(config);
  EXPECT_EQ(a.apply(8.0, 1e-3), 4.0);
  EXPECT_FALSE(a.limiting());  // gain x command passed unchanged: no limit acted
  EXPECT_EQ(a.apply(30.0, 1e-3), 10.0);
  EXPECT_TRUE(a.limiting());
  // At the default gain 1 the command passes to the bit.
  Actuator exact(ActuatorConfig{});
  EXPECT_EQ(exact.apply(0.1 + 0.2, 1e-3), 0.1 + 0.2);
}

}  // namespace
}  // namespace cartpole
