#include "controllers/baselines/excited_lqr_controller.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <set>

#include "src/plant/analytic_plant.h"
#include "tests/controllers/closed_loop.h"

namespace cartpole {
namespace {

using ::testing::HasSubstr;

ExcitedLqrConfig config_of(ExcitationSignal signal, double amplitude) {
  ExcitedLqrConfig c;
  c.excitation = signal;
  c.excitation_amplitude = amplitude;
  return c;
}

TEST(Excitation, ChirpIsTheDocumentedLinearSweep) {
  ExcitedLqrConfig c = config_of(ExcitationSignal::chirp, 2.0);
  c.chirp_start_hz = 0.5;
  c.chirp_end_hz = 4.5;
  c.chirp_sweep_time = 8.0;
  const Excitation e(c);
  for (long long k : {0LL, 1LL, 777LL, 4000LL, 7999LL}) {
    const double t = static_cast<double>(k) * c.dt;
    EXPECT_DOUBLE_EQ(e.at(k), 2.0 * std::sin(2.0 * std::numbers::pi * (0.5 * t + 4.0 * t * t / 16.0))) << k;
  }
  EXPECT_NEAR(e.at(8000), e.at(0), 1e-12) << "the sweep repeats every chirp_sweep_time";
  EXPECT_NEAR(e.at(8123), e.at(123), 1e-9);
}

TEST(Excitation, PrbsIsAMaximumLengthSequenceOfBitsHeldForTheBitTime) {
  ExcitedLqrConfig c = config_of(ExcitationSignal::prbs, 0.5);
  c.prbs_bit_time = 0.01;  // 10 updates per bit
  const Excitation e(c);
  std::vector<double> bits;
  for (long long bit = 0; bit < 1023; ++bit) {
    for (long long k = 1; k < 10; ++k) ASSERT_EQ(e.at(bit * 10 + k), e.at(bit * 10)) << "held over the bit";
    ASSERT_EQ(std::abs(e.at(bit * 10)), 0.5);
    bits.push_back(e.at(bit * 10));
  }
  // An m-sequence of period 1023 has 512 ones and 511 zeros, and no shorter period.
  EXPECT_EQ(std::count(bits.begin(), bits.end(), 0.5), 512);
  for (size_t period : {1u, 3u, 11u, 31u, 33u, 93u, 341u}) {
    bool repeats = true;
    for (size_t i = 0; i + period < bits.size() && repeats; ++i) repeats = bits[i] == bits[i + period];
    EXPECT_FALSE(repeats) << period;
  }
  EXPECT_EQ(e.at(1023 * 10), e.at(0));
  ExcitedLqrConfig other = c;
  other.prbs_seed = 77;
  const Excitation shifted(other);
  bool differs = false;
  for (long long k = 0; k < 500 && !differs; k += 10) differs = shifted.at(k) != e.at(k);
  EXPECT_TRUE(differs) << "another seed starts elsewhere in the sequence";
}

TEST(ExcitedLqrController, CommandsTheLqrForcePlusTheExcitationAndStillBalances) {
  const ExcitedLqrConfig c = config_of(ExcitationSignal::chirp, 1.0);
  ExcitedLqrController controller(c);
  LqrController lqr(c);
  AnalyticPlant plant(CartPoleGeometry::paper_table1(), AnalyticPlantConfig{});
  testing::ClosedLoopOptions options;
  options.duration = 10.0;
  options.initial = JointState{};
  const testing::ClosedLoopRun run = testing::run_closed_loop(controller, plant, options);
  double max_theta = 0.0;
  for (size_t k = 0; k < run.samples.size(); ++k) {
    const testing::ClosedLoopSample& s = run.samples[k];
    const SensedState sensed{s.t, s.state.x, s.state.x_dot, s.state.theta, s.state.theta_dot};
    const double feedback = lqr.update(sensed);
    ASSERT_DOUBLE_EQ(s.force, feedback + controller.excitation().at(static_cast<long long>(k))) << k;
    ASSERT_EQ(s.channels.size(), 3u);
    ASSERT_DOUBLE_EQ(s.channels[2], s.force);
    max_theta = std::max(max_theta, std::abs(s.state.theta));
  }
  EXPECT_GT(max_theta, 1e-3) << "the excitation moves the pole";
  EXPECT_LT(max_theta, 0.3) << "and LQR keeps it up";
}

TEST(ExcitedLqrController, SnapshotKeepsTheExcitationClock) {
  ExcitedLqrController a(config_of(ExcitationSignal::prbs, 1.0));
  for (int k = 0; k < 137; ++k) a.update(SensedState{});
  ExcitedLqrController b(config_of(ExcitationSignal::prbs, 1.0));
  b.restore(*a.snapshot());
  for (int k = 0; k < 200; ++k) ASSERT_EQ(a.update(SensedState{}), b.update(SensedState{})) << k;
  a.reset();
  ExcitedLqrController fresh(config_of(ExcitationSignal::prbs, 1.0));
  EXPECT_EQ(a.update(SensedState{}), fresh.update(SensedState{}));
}

TEST(ExcitedLqrController, RefusesBadExcitationFields) {
  ExcitedLqrConfig c;
  c.excitation_amplitude = 0.0;
  EXPECT_THAT([&] { ExcitedLqrController x(c); }, ::testing::ThrowsMessage<Error>(HasSubstr("excitation_amplitude")));
  c = ExcitedLqrConfig{};
  c.prbs_seed = 0;
  EXPECT_THAT([&] { ExcitedLqrController x(c); }, ::testing::ThrowsMessage<Error>(HasSubstr("controller.prbs_seed: expected a whole number in 1 .. 1023")));
  EXPECT_THAT([&] { set_config_field(excited_lqr_config_fields(), c, "excitation", "sine"); },
              ::testing::ThrowsMessage<Error>(HasSubstr("controller.excitation: expected chirp or prbs, got 'sine'")));
}

}  // namespace
}  // namespace cartpole
