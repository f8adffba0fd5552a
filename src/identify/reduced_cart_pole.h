// The fit's own copy of the closed-form plant, templated on the scalar so Ceres can differentiate
// it automatically (ceres::Jet): the same Lagrange equations as AnalyticPlant, written in the
// handful of numbers they depend on, and the same classical RK4 with damping and smoothed Coulomb
// friction at every stage that FrictionalStepper runs when it has no friction events to locate
// (PlantPrediction, FrictionModel::smoothed). tests/identify/reduced_cart_pole_test.cc checks it
// against PlantPrediction to 1e-12.
//
// With S the pole's first moment about the pivot (m·r⊥ at θ = 0, perpendicular to the axis a),
// c = cos θ, s = sin θ and e the rail direction:
//   (M + m) ẍ + (c·Q − s·P) θ̈ = F + (M+m) g·e + (c·P + s·Q) θ̇² − b_x ẋ − f_x tanh(ẋ / v_x)
//   (c·Q − s·P) ẍ + J_pivot θ̈  = c·G₂ − s·G₁ − b_θ θ̇ − f_θ tanh(θ̇ / v_θ)
// where P = e·S, Q = e·(a × S), G₁ = g·S, G₂ = g·(a × S). The mass properties enter as
// M + m, m·l (S = m·l·u plus what links welded to the pole add) and J + m·l² (J_pivot): the
// combinations the data determine.
#pragma once

#include <array>
#include <cmath>

#include "cartpole/model/model_description.h"
#include "src/identify/experiment_log.h"
#include "src/identify/identification_parameters.h"
#include "src/identify/plant_prediction.h"

namespace cartpole::identify {

// The model's constant geometry, reduced: each projection of S as (coefficient of m·l) and (the
// part links welded to the pole add), likewise the masses and the pivot inertia.
struct ReducedGeometry {
  double mass_offset = 0.0;     // (M + m) of the plant − cart.mass − pole.mass: welded links
  double inertia_offset = 0.0;  // J_pivot − pole.inertia − pole.mass·pole.com²
  double P_per_ml = 0.0, P_offset = 0.0;
  double Q_per_ml = 0.0, Q_offset = 0.0;
  double G1_per_ml = 0.0, G1_offset = 0.0;
  double G2_per_ml = 0.0, G2_offset = 0.0;
  double gravity_along_rail = 0.0;  // g·e, m/s²
};

// From the model as loaded (its own parameter values define the offsets). Throws cartpole::Error
// when the model is not a cart-pole the fit can scale (model_parameter_values()).
ReducedGeometry reduced_geometry(const ModelDescription& base, double gravity);

// The plant for one set of parameter values, in scalar T.
template <typename T>
struct ReducedCartPole {
  T total_mass, pivot_inertia, P, Q, G1, G2;
  T cart_damping, pole_damping, cart_friction, pole_friction, gain;
  double gravity_along_rail = 0.0;
  double cart_smoothing, pole_smoothing;  // m/s, rad/s: the friction's tanh(v / smoothing)

  ReducedCartPole(const ReducedGeometry& g, const std::array<T, kParameterCount>& v,
                  double cart_friction_smoothing = kCartFrictionSmoothing, double pole_friction_smoothing = kPoleFrictionSmoothing)
      : cart_smoothing(cart_friction_smoothing), pole_smoothing(pole_friction_smoothing) {
    const T& m = v[static_cast<size_t>(ParameterKey::pole_mass)];
    const T& l = v[static_cast<size_t>(ParameterKey::pole_com)];
    const T ml = m * l;
    total_mass = v[static_cast<size_t>(ParameterKey::cart_mass)] + m + g.mass_offset;
    pivot_inertia = v[static_cast<size_t>(ParameterKey::pole_inertia)] + ml * l + g.inertia_offset;
    P = ml * g.P_per_ml + g.P_offset;
    Q = ml * g.Q_per_ml + g.Q_offset;
    G1 = ml * g.G1_per_ml + g.G1_offset;
    G2 = ml * g.G2_per_ml + g.G2_offset;
    cart_damping = v[static_cast<size_t>(ParameterKey::cart_damping)];
    pole_damping = v[static_cast<size_t>(ParameterKey::pole_damping)];
    cart_friction = v[static_cast<size_t>(ParameterKey::cart_friction)];
    pole_friction = v[static_cast<size_t>(ParameterKey::pole_friction)];
    gain = v[static_cast<size_t>(ParameterKey::actuator_gain)];
    gravity_along_rail = g.gravity_along_rail;
  }

  // d/dt of (x, θ, ẋ, θ̇) under the cart force F (already scaled by the gain).
  std::array<T, 4> derivative(const std::array<T, 4>& s, const T& force) const {
    using std::cos;
    using std::sin;
    using std::tanh;
    const T c = cos(s[1]), sn = sin(s[1]);
    const T coupling = c * Q - sn * P;
    const T q_x = force + total_mass * gravity_along_rail + (c * P + sn * Q) * (s[3] * s[3]) - cart_damping * s[2] -
                  cart_friction * tanh(s[2] / cart_smoothing);
    const T q_theta = c * G2 - sn * G1 - pole_damping * s[3] - pole_friction * tanh(s[3] / pole_smoothing);
    const T inverse_det = T(1.0) / (total_mass * pivot_inertia - coupling * coupling);
    return {s[2], s[3], (pivot_inertia * q_x - coupling * q_theta) * inverse_det,
            (total_mass * q_theta - coupling * q_x) * inverse_det};
  }

  // One classical RK4 step of h with the force held.
  void step(std::array<T, 4>& s, const T& force, double h) const {
    const auto add = [](const std::array<T, 4>& a, double k, const std::array<T, 4>& b) {
      return std::array<T, 4>{a[0] + k * b[0], a[1] + k * b[1], a[2] + k * b[2], a[3] + k * b[3]};
    };
    const std::array<T, 4> k1 = derivative(s, force);
    const std::array<T, 4> k2 = derivative(add(s, 0.5 * h, k1), force);
    const std::array<T, 4> k3 = derivative(add(s, 0.5 * h, k2), force);
    const std::array<T, 4> k4 = derivative(add(s, h, k3), force);
    for (int i = 0; i < 4; ++i) s[i] = s[i] + (h / 6.0) * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
  }

  // Whether the values make a cart-pole (a positive-definite mass matrix at every angle).
  bool valid() const {
    const T largest_coupling_squared = P * P + Q * Q;
    return total_mass > T(0.0) && pivot_inertia > T(0.0) && total_mass * pivot_inertia > largest_coupling_squared;
  }

  // The predicted (x, θ) at samples first .. first+count-1 of `log` from `state` = (x, θ, ẋ, θ̇)
  // at sample `first`, the commanded force delayed by `delay_steps` physics steps and scaled by
  // the gain, handed to `sample(k, x, θ)`. Needs first·substeps >= delay_steps.
  template <typename Sample>
  void predict(const ExperimentLog& log, size_t first, size_t count, std::array<T, 4> state, int delay_steps,
               double physics_step, Sample&& sample) const {
    long long step_index = static_cast<long long>(first) * log.substeps;
    for (size_t k = 0; k < count; ++k) {
      sample(k, state[0], state[1]);
      if (k + 1 == count) break;
      for (int sub = 0; sub < log.substeps; ++sub, ++step_index) {
        const long long delayed = step_index - delay_steps;
        const size_t force_sample = static_cast<size_t>(delayed < 0 ? 0 : delayed / log.substeps);
        step(state, gain * log.force[force_sample], physics_step);
      }
    }
  }
};

}  // namespace cartpole::identify
