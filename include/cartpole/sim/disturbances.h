// External disturbances as data: what is applied (a kind with its parameters) and when (a
// schedule). They enter the plant on the disturbance channels of PlantInput, never as actuation.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "cartpole/core/schedule.h"
#include "cartpole/model/model_description.h"
#include "cartpole/plant/plant.h"

namespace cartpole {

enum class DisturbanceKind {
  pole_torque,     // pure torque `torque` [N·m] about the pole axis a_W (+ tilts toward +theta)
  paper_phi,       // the paper's phi [rad/s²] in theta_ddot, as the equivalent pole torque at theta = 0
  force_at_point,  // force [N] at `point` on `link`, each in world or link frame
  cart_force,      // force [N] along the cart axis, on the disturbance channel (not the actuator)
  impulse,         // `impulse` [N·s] (vector) at `point` on `link`, delivered over one physics step
};

struct Disturbance {
  DisturbanceKind kind = DisturbanceKind::pole_torque;
  std::string label;       // e.g. "paper_phi[0]", used in telemetry column names
  double magnitude = 0.0;  // N·m (pole_torque), rad/s² (paper_phi), N (cart_force)
  int link = -1;           // force_at_point, impulse
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Frame point_frame = Frame::link;
  Eigen::Vector3d vector = Eigen::Vector3d::Zero();  // force [N] or impulse [N·s]
  Frame vector_frame = Frame::world;
  double impulse_time = 0.0;  // s, impulse only: delivered over the step containing this time
  Schedule schedule;
};

// The disturbances of a scenario, resolved against the model (paper_phi -> torque).
class Disturbances {
 public:
  Disturbances(std::vector<Disturbance> list, const ModelDescription& model, const Eigen::Vector3d& gravity_W);

  // Adds the disturbances active over the step [t, t + dt) to `input`; fills `magnitudes` with
  // each entry's signed magnitude in its telemetry unit (0 when off).
  void apply(double t, double dt, PlantInput& input, std::vector<double>& magnitudes) const;

  const std::vector<Disturbance>& list() const { return list_; }
  // Pole torque [N·m] equivalent to phi = 1 rad/s² at theta = 0 for this model.
  double torque_per_unit_phi() const { return torque_per_unit_phi_; }
  // Telemetry column name and unit of each entry.
  std::vector<std::string> column_names() const;

 private:
  std::vector<Disturbance> list_;
  int cart_link_ = -1;
  int pole_link_ = -1;
  Eigen::Vector3d a_W_ = Eigen::Vector3d::UnitY();
  Eigen::Vector3d e_W_ = Eigen::Vector3d::UnitX();
  double torque_per_unit_phi_ = 0.0;
};

}  // namespace cartpole
