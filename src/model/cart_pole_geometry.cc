#include "src/model/cart_pole_geometry.h"

#include <vector>

#include "src/core/demand.h"

namespace cartpole {
namespace {

// X_PC of a joint at coordinate q: origin, then the joint's own motion along/about its axis.
Eigen::Isometry3d joint_transform(const Joint& joint, double q) {
  Eigen::Isometry3d X = joint.origin.isometry();
  switch (joint.type) {
    case JointType::fixed:
      break;
    case JointType::prismatic:
      X.translate(joint.axis * q);
      break;
    case JointType::revolute:
    case JointType::continuous:
      X.rotate(Eigen::AngleAxisd(q, joint.axis));
      break;
  }
  return X;
}

// Index of the joint whose child is this link, or -1 for the root.
int parent_joint_of(const ModelDescription& model, int link) {
  for (size_t j = 0; j < model.joints.size(); ++j) {
    if (model.joints[j].child == link) return static_cast<int>(j);
  }
  return -1;
}

}  // namespace

Eigen::Vector3d CartPoleGeometry::r_W_com(double theta) const {
  return Eigen::AngleAxisd(theta, a_W) * (R_W_pole0 * p_P_com);
}

double CartPoleGeometry::pole_inertia_about_axis_at_com() const {
  const Eigen::Vector3d a_P = R_W_pole0.transpose() * a_W;
  return a_P.dot(I_P_com * a_P);
}

double CartPoleGeometry::com_distance_from_axis() const {
  return a_W.cross(R_W_pole0 * p_P_com).norm();
}

Eigen::Isometry3d CartPoleGeometry::X_W_cart(double x) const {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = R_W_cart;
  X.translation() = p_W_cart0 + e_W * x;
  return X;
}

Eigen::Isometry3d CartPoleGeometry::X_W_pole(double x, double theta) const {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(theta, a_W).toRotationMatrix() * R_W_pole0;
  X.translation() = p_W_pivot0 + e_W * x;
  return X;
}

CartPoleGeometry CartPoleGeometry::paper_table1() {
  CartPoleGeometry g;
  const double m = 0.2, length = 1.0;
  g.cart_mass = 0.5;
  g.pole_mass = m;
  g.p_P_com = Eigen::Vector3d(0, 0, length / 2);
  const double I = m * length * length / 12.0;
  g.I_P_com = Eigen::Vector3d(I, I, 0.0).asDiagonal();
  return g;
}

CartPoleGeometry geometry_from_model(const ModelDescription& model) {
  CARTPOLE_DEMAND(model.cart_joint >= 0 && model.pole_joint >= 0);
  const Joint& cart_joint = model.cart_joint_description();
  const Joint& pole_joint = model.pole_joint_description();
  // θ = 0 is upright: the pole frame there, and the axis signed so that +θ leans toward +e_W.
  const JointState upright{};
  const Eigen::Isometry3d X_W_cart0 = link_pose_in_world(model, model.cart_link, upright);
  const Eigen::Isometry3d X_W_pole0 = link_pose_in_world(model, model.pole_link, upright);
  // The prismatic axis is expressed in the joint frame, which is the cart frame.
  CartPoleGeometry g;
  g.cart_mass = model.cart_body.mass;
  g.pole_mass = model.pole_body.mass;
  g.R_W_cart = X_W_cart0.linear();
  g.p_W_cart0 = X_W_cart0.translation();
  g.e_W = (g.R_W_cart * cart_joint.axis).normalized();
  g.R_W_pole0 = X_W_pole0.linear();
  g.p_W_pivot0 = X_W_pole0.translation();
  g.a_W = model.pole_angle.theta_sign * (g.R_W_pole0 * pole_joint.axis).normalized();
  g.p_P_com = model.pole_body.com;
  g.I_P_com = model.pole_body.inertia_com;
  return g;
}

Eigen::Isometry3d link_pose_in_world(const ModelDescription& model, int link, const JointState& q) {
  return link_pose_at_joint_positions(model, link, q.x, model.pole_angle.joint_angle(q.theta));
}

Eigen::Isometry3d link_pose_at_joint_positions(const ModelDescription& model, int link,
                                               double cart_position, double pole_joint_angle) {
  std::vector<int> chain;  // joints from this link up to the root
  for (int j = parent_joint_of(model, link); j >= 0;
       j = parent_joint_of(model, model.joints[static_cast<size_t>(j)].parent)) {
    chain.push_back(j);
  }
  Eigen::Isometry3d X_W_L = Eigen::Isometry3d::Identity();
  for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
    const double coordinate = *it == model.cart_joint   ? cart_position
                              : *it == model.pole_joint ? pole_joint_angle
                                                        : 0.0;
    X_W_L = X_W_L * joint_transform(model.joints[static_cast<size_t>(*it)], coordinate);
  }
  return X_W_L;
}

}  // namespace cartpole
