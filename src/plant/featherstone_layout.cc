#include "src/plant/featherstone_layout.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <sstream>
#include <string>

#include "cartpole/core/error.h"
#include "src/model/cart_pole_geometry.h"

namespace cartpole {
namespace {

std::string location(const ModelDescription& model, int source_line) {
  std::string where = model.source_path.empty() ? "model '" + model.name + "'" : model.source_path;
  if (source_line > 0) where += ":" + std::to_string(source_line);
  return where;
}

[[noreturn]] void fail_link(const ModelDescription& model, const Link& link, const std::string& what) {
  throw Error(location(model, link.source_line) + ": link '" + link.name + "': " + what);
}

[[noreturn]] void fail_joint(const ModelDescription& model, const Joint& joint, const std::string& what) {
  throw Error(location(model, joint.source_line) + ": joint '" + joint.name + "': " + what);
}

std::string str(const Eigen::Vector3d& v) {
  std::ostringstream out;
  out << v.x() << " " << v.y() << " " << v.z();
  return out.str();
}

void check_index(const ModelDescription& model, int index, size_t count, const char* field) {
  if (index < 0 || static_cast<size_t>(index) >= count) {
    throw Error(location(model, 0) + ": ModelDescription." + field + " must index one of the " +
                std::to_string(count) + " entries (got " + std::to_string(index) + ")");
  }
}

// The multibody has exactly two moving bodies: the cart and the pole, each with the links welded
// to it (their mass is in ModelDescription::cart_body / pole_body).
void check_topology(const ModelDescription& model) {
  check_index(model, model.base_link, model.links.size(), "base_link");
  check_index(model, model.cart_link, model.links.size(), "cart_link");
  check_index(model, model.pole_link, model.links.size(), "pole_link");
  check_index(model, model.cart_joint, model.joints.size(), "cart_joint");
  check_index(model, model.pole_joint, model.joints.size(), "pole_joint");
  const Joint& cart_joint = model.cart_joint_description();
  const Joint& pole_joint = model.pole_joint_description();
  if (cart_joint.type != JointType::prismatic) {
    fail_joint(model, cart_joint, "the cart joint must be prismatic");
  }
  if (pole_joint.type != JointType::revolute && pole_joint.type != JointType::continuous) {
    fail_joint(model, pole_joint, "the pole joint must be revolute or continuous");
  }
  if (cart_joint.child != model.cart_link || cart_joint.parent == model.cart_link ||
      cart_joint.parent == model.pole_link) {
    fail_joint(model, cart_joint, "expected child link '" + model.cart().name +
                                      "' and a parent on the fixed base");
  }
  if (pole_joint.child != model.pole_link) {
    fail_joint(model, pole_joint, "expected child '" + model.pole().name + "'");
  }
  for (const Joint& joint : model.joints) {
    if (&joint == &cart_joint || &joint == &pole_joint) continue;
    if (joint.type != JointType::fixed) {
      fail_joint(model, joint, "only the cart and pole joints may move; expected a fixed joint");
    }
  }
}

void check_unit_axis(const ModelDescription& model, const Joint& joint) {
  if (!joint.axis.allFinite() || std::abs(joint.axis.norm() - 1.0) > 1e-9) {
    fail_joint(model, joint, "axis must be a unit vector (got " + str(joint.axis) + ")");
  }
}

const Inertial& checked_inertial(const ModelDescription& model, const Link& link, const Inertial& inertial) {
  if (!std::isfinite(inertial.mass) || inertial.mass < 0.0) {
    fail_link(model, link, "mass (with the links welded to it) must be finite and >= 0 kg (got " +
                               std::to_string(inertial.mass) + ")");
  }
  if (!inertial.com.allFinite()) fail_link(model, link, "COM must be finite (got " + str(inertial.com) + ")");
  const Eigen::Matrix3d& I = inertial.inertia_com;
  const double scale = std::max(I.cwiseAbs().maxCoeff(), 1e-300);
  if (!I.allFinite() || (I - I.transpose()).cwiseAbs().maxCoeff() > 1e-12 * scale) {
    fail_link(model, link, "inertia must be a finite symmetric matrix");
  }
  const Eigen::Vector3d moments = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I).eigenvalues();
  if (moments.minCoeff() < -1e-12 * scale) {
    fail_link(model, link, "inertia must be positive semi-definite (principal moments " + str(moments) + ")");
  }
  return inertial;
}

std::optional<JointRange> enforced_limits(const ModelDescription& model, const Joint& joint) {
  if (!joint.limits || joint.type == JointType::continuous) return std::nullopt;
  const double lower = joint.limits->lower, upper = joint.limits->upper;
  if (std::isnan(lower) || std::isnan(upper)) fail_joint(model, joint, "limits must be numbers");
  if (std::abs(lower) >= kUnboundedJointLimit && std::abs(upper) >= kUnboundedJointLimit) {
    return std::nullopt;
  }
  if (!(lower < upper)) {
    fail_joint(model, joint, "limit lower must be < upper (got lower " + std::to_string(lower) +
                                 ", upper " + std::to_string(upper) + ")");
  }
  return JointRange{lower, upper};
}

}  // namespace

PrincipalFrame principal_frame(const Inertial& inertial) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(inertial.inertia_com);
  Eigen::Matrix3d axes = solver.eigenvectors();
  if (axes.determinant() < 0.0) axes.col(2) = -axes.col(2);  // a rotation, not a reflection
  PrincipalFrame frame;
  frame.X_LB.linear() = axes;
  frame.X_LB.translation() = inertial.com;
  frame.moments = solver.eigenvalues().cwiseMax(0.0);  // clip round-off below zero
  return frame;
}

FeatherstoneLayout featherstone_layout(const ModelDescription& model) {
  check_topology(model);
  const Joint& cart_joint = model.cart_joint_description();
  const Joint& pole_joint = model.pole_joint_description();
  check_unit_axis(model, cart_joint);
  check_unit_axis(model, pole_joint);
  const Inertial& cart_inertial = checked_inertial(model, model.cart(), model.cart_body);
  const Inertial& pole_inertial = checked_inertial(model, model.pole(), model.pole_body);

  // Link frames at the reference configuration (joint frame = child link frame at q = 0): Bullet's
  // joint coordinates are the URDF's, not θ from upright.
  const Eigen::Isometry3d X_W_cart = link_pose_at_joint_positions(model, model.cart_link, 0.0, 0.0);
  const Eigen::Isometry3d X_W_pole = link_pose_at_joint_positions(model, model.pole_link, 0.0, 0.0);
  const PrincipalFrame cart_frame = principal_frame(cart_inertial);
  const PrincipalFrame pole_frame = principal_frame(pole_inertial);
  const Eigen::Isometry3d X_W_cartB = X_W_cart * cart_frame.X_LB;
  const Eigen::Isometry3d X_W_poleB = X_W_pole * pole_frame.X_LB;

  FeatherstoneLayout layout;
  FeatherstoneLink& cart = layout.cart;
  cart.mass = cart_inertial.mass;
  cart.principal_inertia = cart_frame.moments;
  cart.X_LB = cart_frame.X_LB;
  // Parent = the fixed base, whose body frame is the world frame.
  cart.rot_parent_to_this = Eigen::Quaterniond(X_W_cartB.linear().transpose());
  cart.joint_axis_B = cart_frame.X_LB.linear().transpose() * cart_joint.axis;
  cart.parent_com_to_pivot = X_W_cart.translation();  // the pivot is the joint frame origin
  cart.pivot_to_com_B = cart_frame.X_LB.linear().transpose() * cart_inertial.com;

  FeatherstoneLink& pole = layout.pole;
  pole.mass = pole_inertial.mass;
  pole.principal_inertia = pole_frame.moments;
  pole.X_LB = pole_frame.X_LB;
  pole.rot_parent_to_this = Eigen::Quaterniond(X_W_poleB.linear().transpose() * X_W_cartB.linear());
  pole.joint_axis_B = pole_frame.X_LB.linear().transpose() * pole_joint.axis;
  pole.parent_com_to_pivot =
      X_W_cartB.linear().transpose() * (X_W_pole.translation() - X_W_cartB.translation());
  pole.pivot_to_com_B = pole_frame.X_LB.linear().transpose() * pole_inertial.com;

  layout.track_limits = enforced_limits(model, cart_joint);
  layout.pole_limits = enforced_limits(model, pole_joint);
  return layout;
}

}  // namespace cartpole
