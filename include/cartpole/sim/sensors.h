// Sensors: turn the true joint state into what a controller is allowed to see. Each of the four
// channels (x, x_dot, theta, theta_dot) has its own model, applied in this order:
//   delay (the value from `delay` seconds ago) -> bias + Gaussian noise -> quantization
// sampled and held at the channel's own rate. A velocity channel either measures the true
// velocity through that chain, or estimates it by finite differences of its position channel's
// samples, smoothed by a first-order low-pass filter. The default is an ideal sensor (the paper).
#pragma once

#include <array>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "cartpole/core/signals.h"

namespace cartpole {

enum class VelocitySource { measured, finite_difference };

struct SensorChannelConfig {
  double noise_std = 0.0;   // standard deviation of additive Gaussian noise, channel unit
  double bias = 0.0;        // constant offset, channel unit
  double resolution = 0.0;  // quantization step (m/count or rad/count); 0 = none
  double delay = 0.0;       // s, transport delay (rounded to whole physics steps)
  double rate_hz = 0.0;     // sample rate; 0 = sampled at every control update
  // Velocity channels only:
  VelocitySource source = VelocitySource::measured;
  double filter_time_constant = 0.0;  // s, first-order filter on finite differences; 0 = none
};

struct SensorsConfig {
  SensorChannelConfig x, x_dot, theta, theta_dot;
};

// A channel's sample-and-hold and finite-difference state.
struct SensorHold {
  double next_sample_time = 0.0;
  bool has_sample = false;
  double held = 0.0;
  // finite-difference state (of a position channel, for its velocity channel)
  double last_position_sample = 0.0;
  double last_position_time = 0.0;
  bool has_position_sample = false;
  double filtered = 0.0;  // of a finite-difference velocity channel
};

// One channel's state: copies of its generators (exact, the normal distribution's cached second
// value included; a copy, not their text, since a stepped run snapshots at every step) and its
// hold. A state file writes the generators as the standard library's text (operator<<).
struct SensorChannelSnapshot {
  std::mt19937_64 generator;
  std::normal_distribution<double> distribution{0.0, 1.0};
  SensorHold hold;
};

// The sensors' state between two steps (part of a RunState).
struct SensorsSnapshot {
  std::array<SensorChannelSnapshot, 4> channels;  // x, ẋ, θ, θ̇
  std::vector<JointState> history;                // the delay line, oldest first
  double t = 0.0;                                 // s, the last observe() time
};

// The four channels with their delay lines, held samples, noise generators and filters.
class Sensors {
 public:
  // `physics_dt` is the step at which observe() is called; `seed` seeds the noise (one generator
  // per channel, derived from it, so adding noise to one channel leaves the others unchanged).
  Sensors(const SensorsConfig& config, double physics_dt, std::uint64_t seed);

  // Back to the state after construction: generators re-seeded, history and held samples cleared.
  void reset();

  // Records the true state at time t; call once per physics step, before read() at that time.
  void observe(double t, const JointState& true_state);
  // The sensed state at the most recent observe() time.
  SensedState read();

  // Effective delays after rounding to whole steps, for the audit trail.
  double effective_delay(int channel) const;
  // The longest channel delay in physics steps: the delay line holds this many past states + 1.
  int delay_line_steps() const { return max_delay_steps_; }

  // Exact: sensors restored from a snapshot give the same readings as the ones it was taken from.
  // restore() keeps this object's configuration (noise, rates, delays), keeps the newest states of
  // a longer saved delay line.
  SensorsSnapshot snapshot() const;
  void restore(const SensorsSnapshot& snapshot);

 private:
  struct Channel {
    SensorChannelConfig config;
    // Seeded at reset() only for a noisy channel: seeding four 2.5 KiB generators cost about 2 %
    // of an ideal-sensor run. The others are seeded when first snapshotted (snapshot() is const,
    // hence mutable), so a snapshot holds what an eager seeding would have.
    mutable std::mt19937_64 rng;
    mutable bool seeded = false;
    std::normal_distribution<double> normal{0.0, 1.0};
    int delay_steps = 0;
    SensorHold hold;
  };

  void seed(int channel) const;
  double corrupt(Channel& channel, double value);
  double delayed(int channel_index, int delay_steps) const;
  void sample_position(Channel& channel, int index, double t);

  double physics_dt_;
  std::uint64_t seed_;
  Channel channels_[4];
  // The delay line: a ring of up to history_capacity_ = max_delay_steps_ + 1 states (a deque
  // allocated and freed a block every few steps), history_size_ of them filled from
  // history_oldest_ on. It grows while it fills, so a long delay costs memory only as it is used.
  std::vector<JointState> history_;
  size_t history_capacity_ = 1;
  size_t history_oldest_ = 0;
  size_t history_size_ = 0;
  double t_ = 0.0;
  int max_delay_steps_ = 0;
};

}  // namespace cartpole
