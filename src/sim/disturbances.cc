#include "cartpole/sim/disturbances.h"

#include <Eigen/LU>
#include <cmath>

#include "cartpole/plant/analytic_plant.h"

namespace cartpole {

Disturbances::Disturbances(std::vector<Disturbance> list, const ModelDescription& model,
                           const Eigen::Vector3d& gravity_W)
    : list_(std::move(list)), cart_link_(model.cart_link), pole_link_(model.pole_link) {
  AnalyticPlantConfig config;
  config.gravity_W = gravity_W;
  AnalyticPlant reference(model, config);
  a_W_ = reference.geometry().a_W;
  e_W_ = reference.geometry().e_W;
  // A pole torque tau adds (M^-1)_22 tau to theta_ddot, so phi corresponds to tau = phi/(M^-1)_22
  // at theta = 0 (controller.md: tau = phi m l² (4/3 - m/(M+m)) = phi/19.09 for Table 1).
  const Eigen::Matrix2d M_inv = reference.mass_matrix(JointState{}).inverse();
  torque_per_unit_phi_ = 1.0 / M_inv(1, 1);
}

void Disturbances::apply(double t, double dt, PlantInput& input, std::vector<double>& magnitudes) const {
  magnitudes.assign(list_.size(), 0.0);
  for (size_t i = 0; i < list_.size(); ++i) {
    const Disturbance& d = list_[i];
    const bool on = d.kind == DisturbanceKind::impulse
                        ? (t <= d.impulse_time + 1e-12 && d.impulse_time < t + dt - 1e-12)
                        : d.schedule.active(t);
    if (!on) continue;
    switch (d.kind) {
      case DisturbanceKind::pole_torque:
        input.link_torques.push_back({pole_link_, a_W_ * d.magnitude, Frame::world});
        magnitudes[i] = d.magnitude;
        break;
      case DisturbanceKind::paper_phi:
        input.link_torques.push_back({pole_link_, a_W_ * (d.magnitude * torque_per_unit_phi_), Frame::world});
        magnitudes[i] = d.magnitude;
        break;
      case DisturbanceKind::force_at_point:
        input.point_forces.push_back({d.link, d.vector, d.vector_frame, d.point, d.point_frame});
        magnitudes[i] = d.vector.norm();
        break;
      case DisturbanceKind::cart_force:
        input.point_forces.push_back({cart_link_, e_W_ * d.magnitude, Frame::world,
                                      Eigen::Vector3d::Zero(), Frame::link});
        magnitudes[i] = d.magnitude;
        break;
      case DisturbanceKind::impulse:
        input.point_forces.push_back({d.link, d.vector / dt, d.vector_frame, d.point, d.point_frame});
        magnitudes[i] = d.vector.norm() / dt;
        break;
    }
  }
}

std::vector<std::string> Disturbances::column_names() const {
  std::vector<std::string> names;
  for (const Disturbance& d : list_) {
    std::string unit;
    switch (d.kind) {
      case DisturbanceKind::pole_torque: unit = "N*m"; break;
      case DisturbanceKind::paper_phi: unit = "rad/s^2"; break;
      default: unit = "N"; break;
    }
    names.push_back("dist_" + d.label + " [" + unit + "]");
  }
  return names;
}

}  // namespace cartpole
