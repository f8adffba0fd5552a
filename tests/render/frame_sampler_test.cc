#include "render/frame_sampler.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "cartpole/core/error.h"
#include "tests/render/synthetic_tape.h"

namespace cartpole {
namespace {

TEST(FrameSamplerTest, FrameCountMatchesTheDurationAtTheFrameRate) {
  const Tape tape = testing::synthetic_tape(2.0, 1e-3, false);
  EXPECT_EQ(FrameSampler(tape, 30.0).frame_count(), 60);
  EXPECT_EQ(FrameSampler(tape, 25.0).frame_count(), 50);
  // A run that ended early at 1.01 s lasts 30 frames at 30 fps (30.3 rounded).
  Tape short_tape = testing::synthetic_tape(1.01, 1e-3, false);
  EXPECT_EQ(FrameSampler(short_tape, 30.0).frame_count(), 30);
}

TEST(FrameSamplerTest, FramesShowTheInterpolatedStateAtKOverFps) {
  // dt = 0.007 s does not divide 1/30 s: frame times fall between rows.
  const Tape tape = testing::synthetic_tape(1.0, 0.007, false);
  FrameSampler sampler(tape, 30.0);
  for (long k = 0; k < sampler.frame_count(); ++k) {
    const FrameState state = sampler.sample(k);
    const double t = static_cast<double>(k) / 30.0;
    EXPECT_DOUBLE_EQ(state.t, t);
    EXPECT_NEAR(state.q.x, 2.0 * t, 1e-9);  // linear in t: interpolation is exact
    EXPECT_NEAR(state.q.theta, 0.2 * std::cos(3.0 * t), 0.2 * 9.0 * 0.007 * 0.007);  // chord error
    // The row in force at t: the last with t_row <= t.
    const size_t row = static_cast<size_t>(std::upper_bound(tape.t.begin(), tape.t.end(), t) - tape.t.begin()) - 1;
    EXPECT_DOUBLE_EQ(state.cart_force, tape.force_applied[row]);  // held input, not interpolated
  }
}

TEST(FrameSamplerTest, AShortPulseBetweenFramesIsStillShown) {
  Tape tape = testing::synthetic_tape(1.0, 1e-3, true);
  for (double& v : tape.disturbance_values) v = 0.0;
  tape.disturbance_values[510] = 250.0;  // one step at t = 0.510 s, between frames 15 and 16
  FrameSampler sampler(tape, 30.0);
  double largest = 0.0;
  long frame_with_pulse = -1;
  for (long k = 0; k < sampler.frame_count(); ++k) {
    const FrameState state = sampler.sample(k);
    if (state.disturbance_values[0] > largest) {
      largest = state.disturbance_values[0];
      frame_with_pulse = k;
    }
  }
  EXPECT_EQ(largest, 250.0);
  EXPECT_EQ(frame_with_pulse, 16);  // the first frame after the pulse
}

TEST(FrameSamplerTest, AnEmptyTapeIsRefused) {
  const Tape empty;
  EXPECT_THROW(FrameSampler(empty, 30.0), Error);
}

}  // namespace
}  // namespace cartpole
