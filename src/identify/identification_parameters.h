// The quantities `cartpole identify` can fit, by key, and the model they make. Each mass property
// and joint dynamics key is a model_overrides entry of the URDF's cart or pole (link or joint, by
// role, so the keys are the same for every model); actuator.gain, sensor.theta_offset and
// input.delay belong to the experiment rather than the URDF (docs/identification.md).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "cartpole/model/model_description.h"
#include "src/model/model_overrides.h"

namespace cartpole::identify {

enum class ParameterKey {
  cart_mass,           // kg, mass of the cart joint's child link
  pole_mass,           // kg, mass of the pole joint's child link
  pole_com,            // m, the pole COM's distance from the pole axis (the link COM scaled to it)
  pole_inertia,        // kg·m², pole inertia about the axis through its COM (tensor scaled to it)
  cart_damping,        // N·s/m
  pole_damping,        // N·m·s/rad
  cart_friction,       // N, Coulomb
  pole_friction,       // N·m, Coulomb
  actuator_gain,       // 1, applied force = gain × commanded force
  sensor_theta_offset  // rad, measured θ = true θ + offset
};
inline constexpr size_t kParameterCount = 10;

struct ParameterInfo {
  ParameterKey key;
  const char* name;  // "pole.mass"
  const char* unit;
  double lower_bound;      // physical bound the fit keeps (-inf: none)
  double typical_scale;    // the fit's unit for a parameter whose model value is 0
  const char* meaning;
};

const std::array<ParameterInfo, kParameterCount>& parameter_table();
const ParameterInfo& info(ParameterKey key);
// "pole.mass" -> key; throws cartpole::Error naming `where` with the keys and a "did you mean".
ParameterKey parameter_key(const std::string& name, const std::string& where);
// The key name for the delay, which is searched over whole steps rather than fitted.
inline constexpr const char* kDelayKey = "input.delay";

// Every key's value: the model's own (or 1 and 0 for gain and offset) until set.
using ParameterValues = std::array<double, kParameterCount>;
inline double& at(ParameterValues& values, ParameterKey key) { return values[static_cast<size_t>(key)]; }
inline double at(const ParameterValues& values, ParameterKey key) { return values[static_cast<size_t>(key)]; }

// The base model's values. Throws cartpole::Error when the pole link has no COM off its axis or no
// inertia about it (nothing to scale).
ParameterValues model_parameter_values(const ModelDescription& model);

// The model_overrides that turn the base model into one with these values (mass properties and
// joint dynamics keys only; gain, offset and delay are not the URDF's). `keys` selects which.
ModelOverrides overrides_for(const ModelDescription& base, const ParameterValues& values,
                             const std::vector<ParameterKey>& keys);

// The base model with every mass property and joint dynamics value applied (through
// apply_model_overrides, so the fit and identified.yaml describe the same model). Throws
// cartpole::Error when the values are not a valid cart-pole.
ModelDescription model_with(const ModelDescription& base, const ParameterValues& values);
// The same with the mass properties only (the fit's plant takes damping and friction itself, and
// numeric differentiation may probe them a hair below 0).
ModelDescription model_with_mass_properties(const ModelDescription& base, const ParameterValues& values);

// The joint dynamics keys only, for the fit's own stepper.
bool is_mass_property(ParameterKey key);

}  // namespace cartpole::identify
