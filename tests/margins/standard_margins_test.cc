#include "src/margins/standard_margins.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace cartpole {
namespace {

const MarginKnob& knob(const std::vector<MarginKnob>& knobs, const std::string& name) {
  const auto it = std::find_if(knobs.begin(), knobs.end(), [&](const MarginKnob& k) { return k.name == name; });
  if (it == knobs.end()) throw std::runtime_error("no knob " + name);
  return *it;
}

TEST(StandardMargins, LqrBalanceHasTheSevenMarginsInOrder) {
  const Scenario s = load_scenario("scenarios/lqr_balance.yaml");
  const std::vector<MarginKnob> knobs = standard_margins(s);
  EXPECT_EQ(margin_names(knobs), (std::vector<std::string>{"delay", "gain_down", "gain_up", "theta_noise", "pole_mass",
                                                           "pole_com", "cart_friction"}));
  // The delay goes to every channel in whole physics steps.
  EXPECT_EQ(knob(knobs, "delay").overrides(0.0374),
            (std::vector<std::string>{"sensors.x.delay=0.037", "sensors.x_dot.delay=0.037", "sensors.theta.delay=0.037",
                                      "sensors.theta_dot.delay=0.037"}));
  EXPECT_EQ(knob(knobs, "gain_up").overrides(3.0), (std::vector<std::string>{"actuator.gain=3"}));
  EXPECT_EQ(knob(knobs, "pole_com").overrides(0.5).back(), "model_overrides.links.pole.com=[0, 0, 0.25]");
  EXPECT_EQ(knob(knobs, "cart_friction").overrides(2.0).back(), "model_overrides.joints.cart_slide.friction=2");
  // Every value of each bracket loads: the knobs write keys the scenario reader accepts.
  for (const MarginKnob& k : knobs) {
    SCOPED_TRACE(k.name);
    for (const double v : {k.lower, k.upper}) EXPECT_NO_THROW(load_scenario("scenarios/lqr_balance.yaml", k.overrides(v)));
  }
}

TEST(StandardMargins, ScaleEachDisturbanceAndSkipFiniteDifferenceVelocities) {
  const Scenario s = load_scenario("scenarios/lab_track_lqr.yaml");
  const std::vector<MarginKnob> knobs = standard_margins(s);
  EXPECT_EQ(knob(knobs, "disturbance:phi").overrides(2.5), (std::vector<std::string>{"disturbances[0].phi=2.5"}));
  // x and theta carry 2 ms; their velocities are differences of them.
  EXPECT_EQ(knob(knobs, "delay").overrides(0.01),
            (std::vector<std::string>{"sensors.x.delay=0.012", "sensors.theta.delay=0.012"}));
  for (const MarginKnob& k : knobs) {
    SCOPED_TRACE(k.name);
    EXPECT_NO_THROW(load_scenario("scenarios/lab_track_lqr.yaml", k.overrides(k.upper)));
  }
}

}  // namespace
}  // namespace cartpole
