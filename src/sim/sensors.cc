#include "cartpole/sim/sensors.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "cartpole/core/error.h"
#include "src/core/number_format.h"

namespace cartpole {
namespace {

enum ChannelIndex { kX = 0, kXDot = 1, kTheta = 2, kThetaDot = 3 };

double component(const JointState& s, int index) {
  switch (index) {
    case kX: return s.x;
    case kXDot: return s.x_dot;
    case kTheta: return s.theta;
    default: return s.theta_dot;
  }
}

// A channel that read() samples (no rate of its own), without noise or quantization and measuring
// (not differencing): its sample is the delayed value plus its bias, what sample_position gives it.
bool plain(const SensorChannelConfig& c) {
  return !(c.noise_std > 0.0) && !(c.resolution > 0.0) && c.rate_hz <= 0.0 && c.source == VelocitySource::measured;
}

}  // namespace

Sensors::Sensors(const SensorsConfig& config, double physics_dt, std::uint64_t seed)
    : physics_dt_(physics_dt), seed_(seed) {
  const SensorChannelConfig* configs[4] = {&config.x, &config.x_dot, &config.theta, &config.theta_dot};
  for (int i = 0; i < 4; ++i) {
    Channel& c = channels_[i];
    c.config = *configs[i];
    // Checked before the cast: a delay of many steps would wrap around the int (load_scenario
    // refuses a delay not shorter than the run; this guards callers that build a config directly).
    const double steps = std::round(c.config.delay / physics_dt_);
    if (!(steps >= 0.0 && steps <= static_cast<double>(std::numeric_limits<int>::max()))) {
      throw Error("sensors: a delay of " + format_double(c.config.delay) + " s at a physics step of " +
                  format_double(physics_dt_) + " s is " + format_double(steps) +
                  " steps, outside the delay line's range of 0 to " + std::to_string(std::numeric_limits<int>::max()));
    }
    c.delay_steps = static_cast<int>(steps);
    max_delay_steps_ = std::max(max_delay_steps_, c.delay_steps);
  }
  history_capacity_ = static_cast<size_t>(max_delay_steps_) + 1;
  reset();
}

void Sensors::reset() {
  history_oldest_ = 0;
  history_size_ = 0;
  t_ = 0.0;
  for (int i = 0; i < 4; ++i) {
    Channel& c = channels_[i];
    c.seeded = false;
    if (c.config.noise_std > 0.0) seed(i);  // the only channels that draw (corrupt())
    c.normal.reset();
    c.hold = SensorHold{};
  }
}

void Sensors::seed(int channel) const {
  // One generator per channel; seed_seq mixes the scenario seed with the channel index.
  std::seed_seq seq{static_cast<std::uint32_t>(seed_), static_cast<std::uint32_t>(seed_ >> 32),
                    static_cast<std::uint32_t>(channel)};
  channels_[channel].rng.seed(seq);
  channels_[channel].seeded = true;
}

double Sensors::effective_delay(int channel) const {
  return channels_[channel].delay_steps * physics_dt_;
}

void Sensors::observe(double t, const JointState& true_state) {
  t_ = t;
  if (history_size_ < history_capacity_) {  // filling: the oldest state is at slot 0
    if (history_size_ < history_.size()) {
      history_[history_size_] = true_state;
    } else {
      history_.push_back(true_state);
    }
    ++history_size_;
  } else {  // full: the newest state takes the oldest one's slot
    history_[history_oldest_] = true_state;
    if (++history_oldest_ == history_capacity_) history_oldest_ = 0;
  }
  // Channels with their own rate sample here, at physics resolution; the rest sample in read().
  for (int pos : {kX, kTheta}) {
    const int vel = pos + 1;
    if (channels_[pos].config.rate_hz > 0.0) sample_position(channels_[pos], pos, t);
    if (channels_[vel].config.source == VelocitySource::measured) {
      if (channels_[vel].config.rate_hz > 0.0) sample_position(channels_[vel], vel, t);
    }
  }
}

double Sensors::delayed(int channel_index, int delay_steps) const {
  const int newest = static_cast<int>(history_size_) - 1;
  const int index = std::max(0, newest - delay_steps);  // before enough history: the oldest state
  size_t slot = history_oldest_ + static_cast<size_t>(index);
  if (slot >= history_capacity_) slot -= history_capacity_;
  return component(history_[slot], channel_index);
}

double Sensors::corrupt(Channel& channel, double value) {
  const SensorChannelConfig& c = channel.config;
  double v = value + c.bias;
  if (c.noise_std > 0.0) v += c.noise_std * channel.normal(channel.rng);
  if (c.resolution > 0.0) v = c.resolution * std::round(v / c.resolution);
  return v;
}

void Sensors::sample_position(Channel& channel, int index, double t) {
  const SensorChannelConfig& c = channel.config;
  SensorHold& hold = channel.hold;
  if (c.rate_hz > 0.0 && hold.has_sample && t + 1e-12 < hold.next_sample_time) return;
  hold.held = corrupt(channel, delayed(index, channel.delay_steps));
  if (c.rate_hz > 0.0) {
    // Next sample on the channel's own grid k / rate, never drifting with physics steps.
    const double period = 1.0 / c.rate_hz;
    hold.next_sample_time = (std::floor(t / period + 1e-9) + 1.0) * period;
  }
  hold.has_sample = true;
  // A finite-difference velocity channel that depends on this position channel updates now.
  if (index == kX || index == kTheta) {
    Channel& velocity = channels_[index + 1];
    if (velocity.config.source == VelocitySource::finite_difference) {
      SensorHold& v = velocity.hold;
      if (hold.has_position_sample && t > hold.last_position_time) {
        const double raw = (hold.held - hold.last_position_sample) / (t - hold.last_position_time);
        const double tau = velocity.config.filter_time_constant;
        const double h = t - hold.last_position_time;
        const double alpha = tau > 0.0 ? h / (tau + h) : 1.0;  // backward-Euler first-order filter
        v.filtered = v.has_sample ? v.filtered + alpha * (raw - v.filtered) : raw;
        v.held = v.filtered;
        v.has_sample = true;
      }
      hold.last_position_sample = hold.held;
      hold.last_position_time = t;
      hold.has_position_sample = true;
    }
  }
}

SensorsSnapshot Sensors::snapshot() const {
  SensorsSnapshot s;
  for (int i = 0; i < 4; ++i) {
    const Channel& c = channels_[i];
    SensorChannelSnapshot& out = s.channels[static_cast<size_t>(i)];
    if (!c.seeded) seed(i);
    out.generator = c.rng;
    out.distribution = c.normal;
    out.hold = c.hold;
  }
  s.history.reserve(history_size_);
  for (size_t i = 0; i < history_size_; ++i) {
    size_t slot = history_oldest_ + i;
    if (slot >= history_capacity_) slot -= history_capacity_;
    s.history.push_back(history_[slot]);
  }
  s.t = t_;
  return s;
}

void Sensors::restore(const SensorsSnapshot& s) {
  // A longer saved delay line is cut to the newest states this one keeps (what it would hold);
  // whether a shorter one is enough is the caller's to check (it knows the step: Simulator).
  for (int i = 0; i < 4; ++i) {
    const SensorChannelSnapshot& in = s.channels[static_cast<size_t>(i)];
    channels_[i].rng = in.generator;
    channels_[i].seeded = true;
    channels_[i].normal = in.distribution;
    channels_[i].hold = in.hold;
  }
  const size_t kept = std::min(s.history.size(), history_capacity_);
  history_.assign(s.history.end() - static_cast<std::ptrdiff_t>(kept), s.history.end());
  history_oldest_ = 0;
  history_size_ = kept;
  t_ = s.t;
}

SensedState Sensors::read() {
  if (plain(channels_[kX].config) && plain(channels_[kXDot].config) && plain(channels_[kTheta].config) &&
      plain(channels_[kThetaDot].config)) {
    // The ideal sensor (and bias or delay only): four copies, not four trips through the chain.
    for (int i = 0; i < 4; ++i) {
      Channel& c = channels_[i];
      c.hold.held = delayed(i, c.delay_steps) + c.config.bias;
      c.hold.has_sample = true;
    }
    return SensedState{t_, channels_[kX].hold.held, channels_[kXDot].hold.held, channels_[kTheta].hold.held,
                       channels_[kThetaDot].hold.held};
  }
  for (int pos : {kX, kTheta}) {
    if (channels_[pos].config.rate_hz <= 0.0) sample_position(channels_[pos], pos, t_);
    Channel& vel = channels_[pos + 1];
    if (vel.config.source == VelocitySource::measured && vel.config.rate_hz <= 0.0) {
      sample_position(vel, pos + 1, t_);
    }
  }
  SensedState s;
  s.t = t_;
  s.x = channels_[kX].hold.held;
  s.x_dot = channels_[kXDot].hold.held;  // finite difference: 0 until two position samples exist
  s.theta = channels_[kTheta].hold.held;
  s.theta_dot = channels_[kThetaDot].hold.held;
  return s;
}

}  // namespace cartpole
