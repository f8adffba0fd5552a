#include "cartpole/sim/sensors.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>

namespace cartpole {
namespace {

constexpr double kDt = 1e-3;

JointState state_at(double t) { return {std::sin(t), std::cos(t), 0.1 * t, 0.1}; }

TEST(Sensors, IdealSensorsReportTheTrueState) {
  Sensors sensors(SensorsConfig{}, kDt, 1);
  sensors.observe(0.25, state_at(0.25));
  const SensedState s = sensors.read();
  EXPECT_EQ(s.t, 0.25);
  EXPECT_EQ(s.x, state_at(0.25).x);
  EXPECT_EQ(s.x_dot, state_at(0.25).x_dot);
  EXPECT_EQ(s.theta, state_at(0.25).theta);
  EXPECT_EQ(s.theta_dot, state_at(0.25).theta_dot);
}

TEST(Sensors, NoiseIsSeededAndHasTheConfiguredSpread) {
  SensorsConfig config;
  config.theta.noise_std = 0.01;
  Sensors a(config, kDt, 42), b(config, kDt, 42), c(config, kDt, 43);
  double sum = 0, sum_sq = 0;
  bool differs_with_seed = false;
  const int n = 20000;
  for (int k = 0; k < n; ++k) {
    const JointState q{0, 0, 0, 0};
    a.observe(k * kDt, q), b.observe(k * kDt, q), c.observe(k * kDt, q);
    const double va = a.read().theta, vb = b.read().theta, vc = c.read().theta;
    EXPECT_EQ(va, vb);
    differs_with_seed |= va != vc;
    sum += va, sum_sq += va * va;
  }
  EXPECT_TRUE(differs_with_seed);
  EXPECT_NEAR(sum / n, 0.0, 3 * 0.01 / std::sqrt(n) * 2);
  EXPECT_NEAR(std::sqrt(sum_sq / n), 0.01, 0.0003);
}

TEST(Sensors, NoiseOnOneChannelLeavesOthersExact) {
  SensorsConfig config;
  config.theta.noise_std = 0.01;
  Sensors sensors(config, kDt, 3);
  sensors.observe(0.0, state_at(0.3));
  EXPECT_EQ(sensors.read().x, state_at(0.3).x);
}

TEST(Sensors, BiasAndQuantization) {
  SensorsConfig config;
  config.theta.bias = 0.003;
  config.theta.resolution = 0.01;
  Sensors sensors(config, kDt, 1);
  sensors.observe(0.0, {0, 0, 0.0141, 0});
  EXPECT_DOUBLE_EQ(sensors.read().theta, 0.02);  // 0.0171 rounds to the nearest count
}

TEST(Sensors, DelayReturnsTheStateFromEarlier) {
  SensorsConfig config;
  config.theta.delay = 0.002;  // two physics steps
  Sensors sensors(config, kDt, 1);
  EXPECT_DOUBLE_EQ(sensors.effective_delay(2), 0.002);
  for (int k = 0; k <= 10; ++k) sensors.observe(k * kDt, {0, 0, static_cast<double>(k), 0});
  EXPECT_DOUBLE_EQ(sensors.read().theta, 8.0);
}

TEST(Sensors, OwnSampleRateHoldsBetweenSamples) {
  SensorsConfig config;
  config.theta.rate_hz = 250;  // every 4 ms
  Sensors sensors(config, kDt, 1);
  std::vector<double> read;
  for (int k = 0; k < 9; ++k) {
    sensors.observe(k * kDt, {0, 0, static_cast<double>(k), 0});
    read.push_back(sensors.read().theta);
  }
  EXPECT_EQ(read, (std::vector<double>{0, 0, 0, 0, 4, 4, 4, 4, 8}));
}

TEST(Sensors, FiniteDifferenceVelocityWithFilter) {
  SensorsConfig config;
  config.theta_dot.source = VelocitySource::finite_difference;
  Sensors raw(config, kDt, 1);
  config.theta_dot.filter_time_constant = 0.01;
  Sensors filtered(config, kDt, 1);
  for (int k = 0; k <= 200; ++k) {
    const JointState q{0, 0, 2.0 * k * kDt, 123.0};  // true velocity 2 rad/s; 123 must not leak
    raw.observe(k * kDt, q), filtered.observe(k * kDt, q);
    raw.read(), filtered.read();
  }
  EXPECT_NEAR(raw.read().theta_dot, 2.0, 1e-9);
  EXPECT_NEAR(filtered.read().theta_dot, 2.0, 1e-6);  // 200 ms after start, 20 time constants
}

TEST(Sensors, FilterLagsAStepInVelocity) {
  SensorsConfig config;
  config.theta_dot.source = VelocitySource::finite_difference;
  config.theta_dot.filter_time_constant = 0.01;
  Sensors sensors(config, kDt, 1);
  double theta = 0;
  double after_one_tau = 0;
  for (int k = 0; k <= 20; ++k) {
    if (k > 10) theta += 1.0 * kDt;  // velocity steps from 0 to 1 rad/s at k = 10
    sensors.observe(k * kDt, {0, 0, theta, 0});
    after_one_tau = sensors.read().theta_dot;
  }
  // Discrete first-order filter, 10 steps of alpha = dt/(tau+dt): 1 - (1-alpha)^10 ~ 0.61.
  const double alpha = kDt / (0.01 + kDt);
  EXPECT_NEAR(after_one_tau, 1.0 - std::pow(1.0 - alpha, 10), 1e-9);
}

// A channel without noise seeds its generator only when snapshotted (seeding costs a few percent of
// an ideal-sensor run): the snapshot still holds the generator an eager seeding gives, so a fork
// that adds noise from it draws what it always did.
TEST(Sensors, SnapshotOfANoiselessChannelHoldsItsSeededGenerator) {
  SensorsConfig config;
  config.x.noise_std = 0.01;
  Sensors sensors(config, kDt, 0x123456789abcdefULL);
  for (int k = 0; k < 5; ++k) {
    sensors.observe(k * kDt, state_at(k * kDt));
    sensors.read();
  }
  const SensorsSnapshot snapshot = sensors.snapshot();
  for (std::uint32_t i = 1; i < 4; ++i) {
    std::seed_seq seq{0x89abcdefU, 0x01234567U, i};
    const std::mt19937_64 eager(seq);
    EXPECT_EQ(snapshot.channels[i].generator, eager) << "channel " << i;
  }
  std::seed_seq seq{0x89abcdefU, 0x01234567U, 0U};
  EXPECT_NE(snapshot.channels[0].generator, std::mt19937_64(seq));  // the noisy channel has drawn
  // The same after a reset (snapshot() seeded them; reset() must not leave a drawn generator).
  sensors.reset();
  EXPECT_EQ(sensors.snapshot().channels[0].generator, std::mt19937_64(seq));
}

// The delay line is a ring: after it wraps, a snapshot still lists the states oldest first, and
// sensors restored from it (with the same or a shorter delay) read what the uninterrupted ones do.
TEST(Sensors, DelayLineSnapshotAfterWrappingRestoresExactly) {
  SensorsConfig config;
  config.theta.delay = 0.003;  // three steps: a ring of four states
  config.x.delay = 0.001;
  Sensors sensors(config, kDt, 1);
  for (int k = 0; k < 10; ++k) sensors.observe(k * kDt, {static_cast<double>(k), 0, 10.0 + k, 0});
  const SensorsSnapshot snapshot = sensors.snapshot();
  ASSERT_EQ(snapshot.history.size(), 4U);
  for (size_t i = 0; i < 4; ++i) EXPECT_EQ(snapshot.history[i].x, 6.0 + static_cast<double>(i));

  Sensors restored(config, kDt, 1);
  restored.restore(snapshot);
  SensorsConfig shorter = config;
  shorter.theta.delay = 0.001;
  Sensors cut(shorter, kDt, 1);
  cut.restore(snapshot);  // keeps the newest two states
  for (int k = 10; k < 20; ++k) {
    const JointState q{static_cast<double>(k), 0, 10.0 + k, 0};
    sensors.observe(k * kDt, q), restored.observe(k * kDt, q), cut.observe(k * kDt, q);
    const SensedState a = sensors.read(), b = restored.read(), c = cut.read();
    EXPECT_EQ(a.theta, 10.0 + k - 3);
    EXPECT_EQ(b.theta, a.theta);
    EXPECT_EQ(b.x, a.x);
    EXPECT_EQ(c.theta, 10.0 + k - 1);
    EXPECT_EQ(c.x, a.x);
  }
}

}  // namespace
}  // namespace cartpole
