// The sensors section: four channels, each with noise, bias, quantization, delay, sample rate
// and (velocities) a source; README "Scenarios" lists the ranges.
#include <cmath>

#include "src/core/number_format.h"
#include "cartpole/core/schedule.h"
#include "src/scenario/scenario_sections.h"
#include "src/scenario/section_fields.h"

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

// The full scale of a channel, in its unit: the bound of its noise, bias and resolution.
double sensor_full_scale(bool velocity, bool angular) {
  if (angular) return velocity ? kThetaDotFullScale : kThetaFullScale;
  return velocity ? kXDotFullScale : kXFullScale;
}

// A channel's fields (README "Scenarios" lists the ranges): beyond its channel's full scale a
// setting models no sensor (a noise of 1e308 m turns the sensed state into inf).
FieldTable<SensorChannelConfig> make_channel_fields(bool velocity, bool angular) {
  using C = SensorChannelConfig;
  const std::string unit = angular ? (velocity ? "rad/s" : "rad") : (velocity ? "m/s" : "m");
  const double scale = sensor_full_scale(velocity, angular);
  const std::string within_scale =
      "the channel's full scale is " +
      (angular && !velocity ? std::string("one revolution, 2π rad") : format_double(scale) + " " + unit);
  const FieldRange up_to_scale{Domain::non_negative, true, 0.0, scale, within_scale};
  std::vector<FieldSpec<C>> fields = {
      number_field("noise_std", unit, &C::noise_std, "standard deviation of additive Gaussian noise", up_to_scale),
      number_field("bias", unit, &C::bias, "constant offset", FieldRange{Domain::any, true, -scale, scale, within_scale})};
  if (angular && !velocity) {
    // Sets the resolution (2π / counts); resolution, read next, takes it as its default.
    fields.push_back({FieldInfo{"counts_per_revolution", "1", std::nullopt,
                                "encoder counts per revolution: resolution = 2π / counts (give one of the two)",
                                "1 to " + std::to_string(kMaxCountsPerRevolution)},
                      [](C& c, FieldSource& r) {
                        if (!r.has("counts_per_revolution")) return;
                        const long long counts = r.integer("counts_per_revolution", std::nullopt, 1, kMaxCountsPerRevolution);
                        c.resolution = 2.0 * M_PI / static_cast<double>(counts);
                      }});
    fields.back().info.default_text = "none";
  }
  fields.push_back(number_field("resolution", unit + " per count", &C::resolution, "quantization step; 0 = none",
                                up_to_scale));
  fields.push_back(number_field("delay", "s", &C::delay,
                                "transport delay, whole physics steps shorter than the run",
                                FieldRange{.domain = Domain::non_negative, .finite = true}));
  fields.push_back(number_field("rate_hz", "Hz", &C::rate_hz,
                                "sample rate, at most 1/plant.dt; 0 = sampled at every control update",
                                FieldRange{.domain = Domain::non_negative, .finite = true}));
  if (velocity) {
    fields.push_back(choice_field("source", &C::source,
                                  {{"measured", VelocitySource::measured},
                                   {"finite_difference", VelocitySource::finite_difference}},
                                  "measured, or finite differences of the position channel (which carry its "
                                  "noise, quantization, delay and rate)"));
    fields.push_back(number_field("filter_time_constant", "s", &C::filter_time_constant,
                                  "first-order filter on finite differences; 0 = none",
                                  FieldRange{Domain::non_negative, true, 0.0, kMaxFilterTimeConstant,
                                             "a slower filter than that reports no velocity but a long average"}));
  }
  return FieldTable<C>(std::move(fields));
}

SensorChannelConfig read_channel(YamlReader r, bool velocity, bool angular, double duration, double dt) {
  SensorChannelConfig c = sensor_channel_fields(velocity, angular).read(r);
  const std::string unit = angular ? (velocity ? "rad/s" : "rad") : (velocity ? "m/s" : "m");
  // Both given: the same quantization twice (a resolved scenario writes both, equal), or two that
  // disagree, of which one would silently win.
  if (angular && !velocity && r.has("counts_per_revolution") && r.has("resolution")) {
    const double from_counts =
        2.0 * M_PI / static_cast<double>(r.integer("counts_per_revolution", std::nullopt, 1, kMaxCountsPerRevolution));
    if (c.resolution != from_counts) {
      r.fail("resolution", format_double(c.resolution) + " " + unit + " disagrees with counts_per_revolution (" +
                               format_double(from_counts) + " " + unit + " per count): give one of the two");
    }
  }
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
  // A channel samples at most once per physics step (observe() runs once per step).
  if (c.rate_hz * dt > 1.0 + 1e-9) {
    r.fail("rate_hz", "expected 0 to " + format_double(1.0 / dt) + " [Hz] (a channel samples at most once per "
                      "physics step of plant.dt = " + format_double(dt) + " s), got " + format_double(c.rate_hz));
  }
  if (velocity) {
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

const FieldTable<SensorChannelConfig>& sensor_channel_fields(bool velocity, bool angular) {
  static const FieldTable<SensorChannelConfig> tables[2][2] = {
      {make_channel_fields(false, false), make_channel_fields(false, true)},
      {make_channel_fields(true, false), make_channel_fields(true, true)}};
  return tables[velocity ? 1 : 0][angular ? 1 : 0];
}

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
