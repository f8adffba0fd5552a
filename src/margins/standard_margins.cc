#include "src/margins/standard_margins.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include "src/core/number_format.h"
#include "cartpole/sim/disturbance_registry.h"

namespace cartpole {
namespace {

std::string number(double value) { return format_double(value); }

std::string vector_text(const Eigen::Vector3d& v) {
  return "[" + number(v.x()) + ", " + number(v.y()) + ", " + number(v.z()) + "]";
}

// controller.nominal set to what the controller designs on now, so that changing the model
// changes only the plant (the mismatch whose margin is searched).
std::vector<std::string> pinned_nominal(const Scenario& scenario) {
  std::vector<std::string> lines;
  if (!scenario.nominal.used) return lines;
  for (const NominalParameter& p : nominal_parameters()) {
    lines.push_back(std::string("controller.nominal.") + p.name + "=" + number(scenario.nominal.nominal.*p.member));
  }
  return lines;
}

// The magnitude field of a disturbance kind: its first required field with a unit that is not a
// time ("force", "impulse", "phi", "torque"); empty when it has none.
std::string magnitude_field(const DisturbanceKind& kind) {
  for (const FieldInfo& f : kind.fields) {
    if (!f.default_text && !f.unit.empty() && f.unit != "s") return f.name;
  }
  return "";
}

}  // namespace

std::vector<MarginKnob> standard_margins(const Scenario& scenario, const PredictedMargins* predicted) {
  const LoopMargins* linear = predicted != nullptr && !predicted->unavailable ? &predicted->margins : nullptr;
  std::vector<MarginKnob> knobs;
  const double dt = scenario.dt;
  const double longest_delay = 0.5 * scenario.duration;
  {
    const SensorsConfig base = scenario.sensors;
    const double upper = linear && linear->delay_margin ? 3.0 * *linear->delay_margin : 0.2;
    MarginKnob k{"delay", "s", "loop delay added to every sensor channel", 0.0, std::min(upper, longest_delay), dt,
                 0.0, true, nullptr};
    k.upper = std::max(std::floor(k.upper / dt) * dt, dt);  // whole steps, at least one
    k.overrides = [base, dt](double v) {
      const std::pair<const char*, const SensorChannelConfig*> channels[4] = {
          {"x", &base.x}, {"x_dot", &base.x_dot}, {"theta", &base.theta}, {"theta_dot", &base.theta_dot}};
      std::vector<std::string> lines;
      for (const auto& [name, channel] : channels) {
        // A velocity by finite differences inherits its position channel's delay.
        if (channel->source == VelocitySource::finite_difference) continue;
        const double delay = channel->delay;
        // Whole physics steps, as the scenario requires of a delay.
        const double steps = std::round((delay + v) / dt);
        lines.push_back(std::string("sensors.") + name + ".delay=" + format_audit_number(steps * dt));  // as a user types it
      }
      return lines;
    };
    knobs.push_back(k);
  }
  const double gain = scenario.actuator.gain;
  auto gain_lines = [gain](double v) { return std::vector<std::string>{"actuator.gain=" + number(gain * v)}; };
  knobs.push_back({"gain_down", "1", "actuator gain factor below 1", 0.0, 1.0, 0.0, 1.0, true, gain_lines});
  const double gain_upper = linear && linear->gain_up ? std::min(1e4, 2.0 * *linear->gain_up) : 20.0;
  knobs.push_back({"gain_up", "1", "actuator gain factor above 1", 1.0, gain_upper, 0.0, 1.0, true, gain_lines});
  {
    const double noise = scenario.sensors.theta.noise_std;
    knobs.push_back({"theta_noise", "rad", "noise std added to the theta sensor", 0.0, 1.0, 0.0, 0.0, false,
                     [noise](double v) { return std::vector<std::string>{"sensors.theta.noise_std=" + number(noise + v)}; }});
  }
  const std::vector<std::string> pinned = pinned_nominal(scenario);
  const Link& pole = scenario.model.pole();
  if (pole.inertial) {
    const std::string link = "model_overrides.links." + pole.name;
    const double mass = pole.inertial->mass;
    const Eigen::Vector3d com = pole.inertial->com;
    knobs.push_back({"pole_mass", "1", "factor on the pole link's mass (" + format_audit_number(mass) + " kg)", 1.0,
                     10.0, 0.0, 1.0, true, [pinned, link, mass](double v) {
                       std::vector<std::string> lines = pinned;
                       lines.push_back(link + ".mass=" + number(mass * v));
                       return lines;
                     }});
    knobs.push_back({"pole_com", "1", "factor on the pole link's COM position " + vector_text(com) + " m", 0.1, 1.0,
                     0.0, 1.0, true, [pinned, link, com](double v) {
                       std::vector<std::string> lines = pinned;
                       lines.push_back(link + ".com=" + vector_text(com * v));
                       return lines;
                     }});
  }
  {
    const Joint& cart = scenario.model.cart_joint_description();
    const std::string key = "model_overrides.joints." + cart.name + ".friction=";
    knobs.push_back({"cart_friction", "N", "Coulomb friction of the cart joint '" + cart.name + "'", cart.friction,
                     std::max(cart.friction + 1.0, 100.0), 0.0, cart.friction, false, [pinned, key](double v) {
                       std::vector<std::string> lines = pinned;
                       lines.push_back(key + number(v));
                       return lines;
                     }});
  }
  const YAML::Node disturbances = scenario.resolved["disturbances"];
  for (size_t i = 0; i < scenario.disturbances.size(); ++i) {
    const DisturbanceSpec& spec = scenario.disturbances[i];
    const DisturbanceKind* kind = disturbance_registry().find(spec.kind);
    if (kind == nullptr) continue;
    const std::string field = magnitude_field(*kind);
    if (field.empty() || !disturbances || !disturbances[i] || !disturbances[i][field]) continue;
    const YAML::Node value = YAML::Clone(disturbances[i][field]);
    const std::string key = "disturbances[" + std::to_string(i) + "]." + field + "=";
    knobs.push_back({"disturbance:" + spec.label, "1",
                     "factor on disturbances[" + std::to_string(i) + "]." + field + " (" + spec.kind + ")", 0.0, 10.0, 0.0,
                     1.0, false, [value, key](double v) {
                       std::string text;
                       if (value.IsSequence()) {
                         text = "[";
                         for (size_t j = 0; j < value.size(); ++j) {
                           text += (j == 0 ? "" : ", ") + number(value[j].as<double>() * v);
                         }
                         text += "]";
                       } else {
                         text = number(value.as<double>() * v);
                       }
                       return std::vector<std::string>{key + text};
                     }});
  }
  return knobs;
}

std::vector<std::string> margin_names(const std::vector<MarginKnob>& knobs) {
  std::vector<std::string> names;
  for (const MarginKnob& k : knobs) names.push_back(k.name);
  return names;
}

}  // namespace cartpole
