#include "src/plant/analytic_plant.h"

#include <Eigen/LU>

namespace cartpole {

AnalyticPlant::AnalyticPlant(const CartPoleGeometry& geometry, const AnalyticPlantConfig& config)
    : geometry_(geometry), config_(config) {}

AnalyticPlant::AnalyticPlant(const ModelDescription& model, const AnalyticPlantConfig& config)
    : geometry_(geometry_from_model(model)),
      config_(config),
      cart_link_(model.cart_link),
      pole_link_(model.pole_link),
      model_(model),
      stepper_(joint_dynamics_of(model)) {}

void AnalyticPlant::set_state(const JointState& state) {
  state_ = state;
  time_ = 0.0;
  joint_forces_ = JointDynamicsForces{};
  if (stepper_.dynamics().any()) {
    joint_forces_ = stepper_.forces_at(state_, [this](const JointState& q, const Eigen::Vector2d& extra) -> Eigen::Vector2d {
      return mass_matrix_of(q).partialPivLu().solve(generalized_forces(q, PlantInput{}) + extra);
    });
  }
}

PlantSnapshot AnalyticPlant::snapshot() const {
  PlantSnapshot s;
  s.engine = name();
  s.state = state_;
  s.coordinates = {state_.x, state_.x_dot, state_.theta, state_.theta_dot};
  s.time = time_;
  s.joint_forces = joint_forces_;
  return s;
}

void AnalyticPlant::restore(const PlantSnapshot& s) {
  check_snapshot_engine(s, name(), 4);
  state_ = JointState{s.coordinates[0], s.coordinates[1], s.coordinates[2], s.coordinates[3]};
  time_ = s.time;
  joint_forces_ = s.joint_forces;
}

Eigen::Matrix2d AnalyticPlant::mass_matrix(const JointState& state) { return mass_matrix_of(state); }

Eigen::Matrix2d AnalyticPlant::mass_matrix_of(const JointState& state) const {
  const CartPoleGeometry& g = geometry_;
  const Eigen::Vector3d r = g.r_W_com(state.theta);
  const Eigen::Vector3d w = g.a_W.cross(r);
  const double coupling = g.pole_mass * g.e_W.dot(w);
  Eigen::Matrix2d M;
  M << g.cart_mass + g.pole_mass, coupling,
       coupling, g.pole_inertia_about_axis_at_com() + g.pole_mass * w.squaredNorm();
  return M;
}

Eigen::Vector2d AnalyticPlant::generalized_forces(const JointState& state,
                                                  const PlantInput& input) const {
  const CartPoleGeometry& g = geometry_;
  const Eigen::Vector3d r = g.r_W_com(state.theta);
  const Eigen::Vector3d w = g.a_W.cross(r);
  const Eigen::Vector3d r_perp = r - g.a_W * g.a_W.dot(r);
  const Eigen::Vector3d& gravity = config_.gravity_W;

  double Q_x = input.cart_force + (g.cart_mass + g.pole_mass) * gravity.dot(g.e_W) +
               g.pole_mass * g.e_W.dot(r_perp) * state.theta_dot * state.theta_dot;
  double Q_theta = input.pole_joint_torque + g.pole_mass * gravity.dot(w);

  const Eigen::Isometry3d X_W_pole = g.X_W_pole(state.x, state.theta);
  for (const PointForce& pf : input.point_forces) {
    const int body = body_of(pf.link);
    if (body == pole_link_) {
      const Eigen::Isometry3d X_W_link = X_W_pole * X_body_link(pf.link);
      const Eigen::Vector3d f_W = pf.force_frame == Frame::world ? pf.force : X_W_link.linear() * pf.force;
      const Eigen::Vector3d p_W = pf.point_frame == Frame::world ? pf.point : X_W_link * pf.point;
      const Eigen::Vector3d s_W = p_W - X_W_pole.translation();
      Q_x += g.e_W.dot(f_W);
      Q_theta += g.a_W.dot(s_W.cross(f_W));
    } else if (body == cart_link_) {
      const Eigen::Matrix3d R_W_link = g.R_W_cart * X_body_link(pf.link).linear();
      const Eigen::Vector3d f_W = pf.force_frame == Frame::world ? pf.force : R_W_link * pf.force;
      Q_x += g.e_W.dot(f_W);  // the rail takes every other component
    }
  }
  for (const LinkTorque& lt : input.link_torques) {
    if (body_of(lt.link) == pole_link_) {
      const Eigen::Matrix3d R_W_link = X_W_pole.linear() * X_body_link(lt.link).linear();
      const Eigen::Vector3d t_W = lt.frame == Frame::world ? lt.torque : R_W_link * lt.torque;
      Q_theta += g.a_W.dot(t_W);
    }
  }
  return {Q_x, Q_theta};
}

int AnalyticPlant::body_of(int link) const {
  if (link == cart_link_ || link == pole_link_ || !model_) return link;
  if (link < 0 || static_cast<size_t>(link) >= model_->links.size()) return -1;
  return model_->body_of_link(link);
}

Eigen::Isometry3d AnalyticPlant::X_body_link(int link) const {
  const int body = body_of(link);
  if (link == body || !model_) return Eigen::Isometry3d::Identity();
  return link_pose_at_joint_positions(*model_, body, 0.0, 0.0).inverse() *
         link_pose_at_joint_positions(*model_, link, 0.0, 0.0);
}

Eigen::Vector2d AnalyticPlant::accelerations_of(const JointState& state,
                                                const PlantInput& input) const {
  return mass_matrix_of(state).partialPivLu().solve(generalized_forces(state, input));
}

Eigen::Vector2d AnalyticPlant::accelerations(const JointState& state, const PlantInput& input) {
  return accelerations_of(state, input);
}

void AnalyticPlant::step(const PlantInput& input) {
  if (stepper_.dynamics().any()) {
    joint_forces_ = stepper_.step(state_, config_.dt, [&](const JointState& q, const Eigen::Vector2d& extra) -> Eigen::Vector2d {
      return mass_matrix_of(q).partialPivLu().solve(generalized_forces(q, input) + extra);
    });
    time_ += config_.dt;
    return;
  }
  // Classical RK4 on (x, θ, ẋ, θ̇) with the input held over the step.
  using Vec4 = Eigen::Vector4d;
  auto derivative = [&](const Vec4& s) {
    const JointState q{s[0], s[2], s[1], s[3]};
    const Eigen::Vector2d acc = accelerations_of(q, input);
    return Vec4(s[2], s[3], acc[0], acc[1]);
  };
  const double h = config_.dt;
  const Vec4 s0(state_.x, state_.theta, state_.x_dot, state_.theta_dot);
  const Vec4 k1 = derivative(s0);
  const Vec4 k2 = derivative(s0 + 0.5 * h * k1);
  const Vec4 k3 = derivative(s0 + 0.5 * h * k2);
  const Vec4 k4 = derivative(s0 + h * k3);
  const Vec4 s1 = s0 + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  state_ = JointState{s1[0], s1[2], s1[1], s1[3]};
  time_ += h;
}

Eigen::Isometry3d AnalyticPlant::link_pose(int link) const {
  if (link == cart_link_) return geometry_.X_W_cart(state_.x);
  if (link == pole_link_) return geometry_.X_W_pole(state_.x, state_.theta);
  if (model_) return link_pose_in_world(*model_, link, state_);
  return Eigen::Isometry3d::Identity();
}

double AnalyticPlant::total_energy() const {
  const CartPoleGeometry& g = geometry_;
  const Eigen::Vector2d v(state_.x_dot, state_.theta_dot);
  const double kinetic = 0.5 * v.dot(mass_matrix_of(state_) * v);
  const Eigen::Vector3d& gravity = config_.gravity_W;
  const double potential = -(g.cart_mass + g.pole_mass) * gravity.dot(g.e_W) * state_.x -
                           g.pole_mass * gravity.dot(g.r_W_com(state_.theta) - g.r_W_com(0.0));
  return kinetic + potential;
}

}  // namespace cartpole
