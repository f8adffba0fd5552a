// The sensors section: four channels, each with noise, bias, quantization, delay, sample rate
// and (velocities) a source; README "Scenarios" lists the ranges.
#include <cmath>

#include "src/core/number_format.h"
#include "cartpole/core/schedule.h"
#include "src/scenario/scenario_sections.h"

namespace cartpole {
namespace {

// Sensor ranges (README "Scenarios"): the full scale of each channel bounds its noise_std, |bias|
// and resolution; an encoder has at most 2^32 counts per revolution.
constexpr double kXFullScale = 100.0;          // m
constexpr double kXDotFullScale = 100.0;       // m/s
constexpr double kThetaFullScale = 2.0 * M_PI; // rad: one revolution
constexpr double kThetaDotFullScale = 1000.0;  // rad/s
constexpr long long kMaxCountsPerRevolution = 4294967296LL;
constexpr double kMaxFilterTimeConstant = 10.0;  // s

// A sensor setting in [low, high]: beyond its channel's full scale a setting models no sensor (a
// noise of 1e308 m turns the sensed state into inf); README "Scenarios" lists the ranges.
double sensor_setting(YamlReader& r, const std::string& key, double default_value, double low, double high,
                      const std::string& unit, const std::string& why) {
  const double v = finite_number(r, key, default_value, low < 0.0 ? Domain::any : Domain::non_negative, unit);
  if (v < low || v > high) {
    r.fail(key, "expected " + format_double(low) + " to " + format_double(high) + " [" + unit + "] (" + why +
                    "), got " + format_double(v));
  }
  return v;
}

// The full scale of a channel, in its unit: the bound of its noise, bias and resolution.
double sensor_full_scale(bool velocity, bool angular) {
  if (angular) return velocity ? kThetaDotFullScale : kThetaFullScale;
  return velocity ? kXDotFullScale : kXFullScale;
}

SensorChannelConfig read_channel(YamlReader r, bool velocity, bool angular, double duration, double dt) {
  SensorChannelConfig c;
  const std::string unit = angular ? (velocity ? "rad/s" : "rad") : (velocity ? "m/s" : "m");
  const double scale = sensor_full_scale(velocity, angular);
  const std::string within_scale =
      "the channel's full scale is " +
      (angular && !velocity ? std::string("one revolution, 2π rad") : format_double(scale) + " " + unit);
  c.noise_std = sensor_setting(r, "noise_std", c.noise_std, 0.0, scale, unit, within_scale);
  c.bias = sensor_setting(r, "bias", c.bias, -scale, scale, unit, within_scale);
  const bool counts_given = angular && !velocity && r.has("counts_per_revolution");
  if (counts_given) {
    const long long counts = r.integer("counts_per_revolution", std::nullopt, 1, kMaxCountsPerRevolution);
    c.resolution = 2.0 * M_PI / static_cast<double>(counts);
  }
  const double from_counts = c.resolution;
  c.resolution = sensor_setting(r, "resolution", c.resolution, 0.0, scale, unit + " per count", within_scale);
  // Both given: the same quantization twice (a resolved scenario writes both, equal), or two that
  // disagree, of which one would silently win.
  if (counts_given && c.resolution != from_counts) {
    r.fail("resolution", format_double(c.resolution) + " " + unit + " disagrees with counts_per_revolution (" +
                             format_double(from_counts) + " " + unit + " per count): give one of the two");
  }
  c.delay = finite_number(r, "delay", c.delay, Domain::non_negative, "s");
  if (c.delay >= duration) {
    r.fail("delay", "a delay of " + format_double(c.delay) + " s is not shorter than the run (duration = " +
                        format_double(duration) + " s): the channel would only ever report the initial state");
  }
  if (!whole_steps(c.delay, dt)) {
    // The delay line delays by whole physics steps; rounding silently would simulate another rig.
    const double steps = c.delay / dt;
    r.fail("delay", "a delay of " + format_double(c.delay) + " s is not a whole number of physics steps of plant.dt = " +
                        format_double(dt) + " s (" + format_double(steps) + " steps): use " +
                        nearest_whole_steps(c.delay, dt) + " s, or a shorter plant.dt");
  }
  c.rate_hz = finite_number(r, "rate_hz", c.rate_hz, Domain::non_negative, "Hz");
  // A channel samples at most once per physics step (observe() runs once per step).
  if (c.rate_hz * dt > 1.0 + 1e-9) {
    r.fail("rate_hz", "expected 0 to " + format_double(1.0 / dt) + " [Hz] (a channel samples at most once per "
                      "physics step of plant.dt = " + format_double(dt) + " s), got " + format_double(c.rate_hz));
  }
  if (velocity) {
    c.source = r.choice("source", {"measured", "finite_difference"}, "measured") == "measured"
                   ? VelocitySource::measured
                   : VelocitySource::finite_difference;
    c.filter_time_constant = sensor_setting(r, "filter_time_constant", c.filter_time_constant, 0.0,
                                            kMaxFilterTimeConstant, "s",
                                            "a slower filter than that reports no velocity but a long average");
    // Settings that the chosen source would ignore are errors, not silent no-ops.
    if (c.source == VelocitySource::finite_difference) {
      const std::pair<const char*, double> measured_only[] = {
          {"noise_std", c.noise_std}, {"bias", c.bias}, {"resolution", c.resolution}, {"delay", c.delay},
          {"rate_hz", c.rate_hz}};
      for (const auto& [key, value] : measured_only) {
        if (value != 0.0) {
          r.fail(key, "applies only to source: measured; a finite-difference velocity inherits the noise, "
                      "quantization, delay and rate of its position channel");
        }
      }
    } else if (c.filter_time_constant != 0.0) {
      r.fail("filter_time_constant", "applies only to source: finite_difference");
    }
  }
  r.finish();
  return c;
}

}  // namespace

SensorsConfig read_sensors_section(YamlReader& root, double duration, double dt) {
  SensorsConfig sensors;
  YamlReader section = root.mapping("sensors");
  sensors.x = read_channel(section.mapping("x"), false, false, duration, dt);
  sensors.x_dot = read_channel(section.mapping("x_dot"), true, false, duration, dt);
  sensors.theta = read_channel(section.mapping("theta"), false, true, duration, dt);
  sensors.theta_dot = read_channel(section.mapping("theta_dot"), true, true, duration, dt);
  section.finish();
  return sensors;
}

}  // namespace cartpole
