// `pivot_torque`: a torque [N·m] on the pole joint (+ tilts the pole toward +θ). Unlike the
// built-in `pole_torque`, which pushes the pole against the world, its reaction acts on the cart.
// A disturbance kind is one file like this one plus one registration line (main.cc); it reads its
// fields through a FieldTable, so it needs only installed headers and no YAML library.
#pragma once

#include <memory>
#include <utility>

#include "cartpole/core/parameters.h"
#include "cartpole/sim/disturbance_registry.h"

namespace example {

class PivotTorque final : public cartpole::AppliedDisturbance {
 public:
  PivotTorque(cartpole::Schedule schedule, double torque) : schedule_(std::move(schedule)), torque_(torque) {}
  bool active(double t, double) const override { return schedule_.active(t); }
  double apply(double, cartpole::PlantInput& input) const override {
    input.pole_joint_torque += torque_;  // a disturbance channel, never input.cart_force
    return torque_;                      // N·m, the telemetry column dist_<label>
  }
  cartpole::DisturbanceDrawing drawing() const override { return {}; }  // an arrow at the pole tip

 private:
  cartpole::Schedule schedule_;
  double torque_;
};

class PivotTorqueRecipe final : public cartpole::DisturbanceRecipe {
 public:
  explicit PivotTorqueRecipe(double torque) : torque_(torque) {}
  std::unique_ptr<cartpole::AppliedDisturbance> bind(const cartpole::DisturbanceBinding&,
                                                     const cartpole::Schedule& schedule) const override {
    return std::make_unique<PivotTorque>(schedule, torque_);
  }

 private:
  double torque_;
};

struct PivotTorqueSettings {
  double torque = 0.0;  // N·m
};

// Each field stated once: the reader, its messages and `fields` below all come from it.
inline const cartpole::FieldTable<PivotTorqueSettings>& pivot_torque_fields() {
  static const cartpole::FieldTable<PivotTorqueSettings> table({cartpole::number_field(
      "torque", "N*m", &PivotTorqueSettings::torque, "torque on the pole joint, reacting on the cart",
      cartpole::FieldRange{.finite = true}, cartpole::Presence::required)});
  return table;
}

inline cartpole::DisturbanceKind pivot_torque_disturbance() {
  return {.name = "pivot_torque",
          .description = "torque on the pole joint (+ toward +theta), reacting on the cart",
          .unit = "N*m",
          .fields = pivot_torque_fields().infos(),
          .read = [](cartpole::FieldSource& entry) -> std::shared_ptr<const cartpole::DisturbanceRecipe> {
            return std::make_shared<PivotTorqueRecipe>(pivot_torque_fields().read(entry).torque);
          }};
}

}  // namespace example
