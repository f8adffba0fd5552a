// The applied form of the scheduled kinds: while the schedule is on, the same input every step
// (a torque on a link or a force at a point), computed once when the entry is bound.
#pragma once

#include <optional>
#include <utility>

#include "cartpole/sim/disturbance_registry.h"

namespace cartpole {

class ConstantInput final : public AppliedDisturbance {
 public:
  ConstantInput(Schedule schedule, std::optional<LinkTorque> torque, std::optional<PointForce> force,
                double magnitude, DisturbanceDrawing drawing)
      : schedule_(std::move(schedule)),
        torque_(std::move(torque)),
        force_(std::move(force)),
        magnitude_(magnitude),
        drawing_(std::move(drawing)) {}

  bool active(double t, double) const override { return schedule_.active(t); }
  double apply(double, PlantInput& input) const override {
    if (torque_) input.link_torques.push_back(*torque_);
    if (force_) input.point_forces.push_back(*force_);
    return magnitude_;
  }
  DisturbanceDrawing drawing() const override { return drawing_; }

 private:
  Schedule schedule_;
  std::optional<LinkTorque> torque_;
  std::optional<PointForce> force_;
  double magnitude_;
  DisturbanceDrawing drawing_;
};

}  // namespace cartpole
