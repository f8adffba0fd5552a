// derive_cart_pole(): the two rigid bodies of the cart-pole (each moving link with the links
// welded to it) and the upright convention of the pole angle, from the model's links and joints.
#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "cartpole/core/error.h"
#include "src/core/number_format.h"
#include "src/model/cart_pole_geometry.h"
#include "cartpole/model/model_description.h"

namespace cartpole {
namespace {

// Relative size below which a length or a determinant counts as zero: far below anything a model
// states on purpose, far above round-off of the products computed here.
constexpr double kDegenerateRelative = 1e-9;

// The model's file and line, and the element ("link 'cart'"); a model built in memory (no file)
// is named instead: "model 'x'".
SourceLocation where(const ModelDescription& model, int source_line, std::string element) {
  SourceLocation at{model.source_path, source_line, 0, std::move(element), ""};
  if (at.file.empty()) at.via = "model '" + model.name + "'";
  return at;
}

std::string vector_text(const Eigen::Vector3d& v) {
  return format_audit_number(v.x()) + " " + format_audit_number(v.y()) + " " + format_audit_number(v.z());
}

// The mass properties of `carrier` and every link welded to it by fixed joints (recursively), in
// the carrier's frame: masses add, the COM is the mass-weighted mean, inertias move to the common
// COM by the parallel-axis theorem.
Inertial welded_body(const ModelDescription& model, int carrier) {
  struct Part {
    int link;
    Eigen::Isometry3d X_CL;  // the part's link frame in the carrier's frame
  };
  std::vector<Part> parts{{carrier, Eigen::Isometry3d::Identity()}};
  for (size_t next = 0; next < parts.size(); ++next) {
    for (const Joint& joint : model.joints) {
      if (joint.type == JointType::fixed && joint.parent == parts[next].link) {
        parts.push_back({joint.child, parts[next].X_CL * joint.origin.isometry()});
      }
    }
  }
  Inertial body;
  Eigen::Vector3d first_moment = Eigen::Vector3d::Zero();
  for (const Part& part : parts) {
    const std::optional<Inertial>& inertial = model.links[static_cast<size_t>(part.link)].inertial;
    if (!inertial) continue;
    body.mass += inertial->mass;
    first_moment += inertial->mass * (part.X_CL * inertial->com);
  }
  if (!(body.mass > 0.0)) return body;
  body.com = first_moment / body.mass;
  for (const Part& part : parts) {
    const std::optional<Inertial>& inertial = model.links[static_cast<size_t>(part.link)].inertial;
    if (!inertial) continue;
    const Eigen::Matrix3d R = part.X_CL.linear();
    const Eigen::Vector3d d = part.X_CL * inertial->com - body.com;
    body.inertia_com += R * inertial->inertia_com * R.transpose() +
                        inertial->mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
  }
  body.inertia_com = 0.5 * (body.inertia_com + body.inertia_com.transpose());
  return body;
}

// The joint angle in (-π, π] that turns `from` onto `to` about the unit axis `a` (both already
// perpendicular to a), exactly 0 when they are parallel.
double angle_about(const Eigen::Vector3d& a, const Eigen::Vector3d& from, const Eigen::Vector3d& to) {
  return std::atan2(a.dot(from.cross(to)), from.dot(to));
}

PoleAngleConvention find_pole_angle_convention(const ModelDescription& model) {
  const Joint& pole_joint = model.pole_joint_description();
  const SourceLocation at_joint = where(model, pole_joint.source_line, "joint '" + pole_joint.name + "'");
  // The pole's frame and axis at joint angle 0 (x = 0; the cart's travel does not rotate it).
  const Eigen::Isometry3d X_W_pole0 =
      link_pose_at_joint_positions(model, model.pole_link, 0.0, 0.0);
  const Eigen::Vector3d a = (X_W_pole0.linear() * pole_joint.axis).normalized();
  const Eigen::Vector3d e =
      (link_pose_at_joint_positions(model, model.cart_link, 0.0, 0.0).linear() *
       model.cart_joint_description().axis).normalized();
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d up_perp = up - a * a.dot(up);
  if (up_perp.norm() < kDegenerateRelative) {
    throw Error(at_joint, "the pole axis is vertical (" + vector_text(a) +
                " in world): the pole swings in a horizontal plane, so no joint angle is upright");
  }
  const Eigen::Vector3d com = X_W_pole0.linear() * model.pole_body.com;  // from the pivot
  const Eigen::Vector3d com_perp = com - a * a.dot(com);
  const double scale = std::max(com.norm(), 1e-3);
  if (com_perp.norm() < kDegenerateRelative * scale) {
    throw Error(at_joint, "the pole's centre of mass lies on the pole axis (" +
                format_audit_number(com_perp.norm()) + " m from it): gravity has no lever on the pole, "
                "so no joint angle is upright");
  }
  PoleAngleConvention convention;
  convention.upright_joint_angle = angle_about(a, com_perp, up_perp);
  if (convention.upright_joint_angle == -std::numbers::pi) convention.upright_joint_angle = std::numbers::pi;
  const Eigen::Vector3d com_up = Eigen::AngleAxisd(convention.upright_joint_angle, a) * com_perp;
  const double lean_toward_cart = e.dot(a.cross(com_up)) / com_up.norm();  // dx_com/dq per m of COM
  if (std::abs(lean_toward_cart) < 1e-6) {
    throw Error(at_joint, "the pole swings across the cart's travel (cart direction " +
                vector_text(e) + ", pole axis " + vector_text(a) +
                " in world): a cart force cannot move the pole, so it cannot be balanced");
  }
  convention.theta_sign = lean_toward_cart > 0.0 ? 1 : -1;
  if (pole_joint.type == JointType::revolute && pole_joint.limits &&
      std::abs(pole_joint.limits->lower) < kUnboundedJointLimit) {
    const double lower = pole_joint.limits->lower, upper = pole_joint.limits->upper;
    double q = convention.upright_joint_angle;
    const double turn = 2.0 * std::numbers::pi;
    q -= turn * std::floor((q - lower) / turn);  // the first equivalent angle at or above lower
    if (q > upper) {
      throw Error(at_joint, "the joint's <limit> [" + format_audit_number(lower) + ", " +
                  format_audit_number(upper) + "] rad excludes upright (joint angle " +
                  format_audit_number(convention.upright_joint_angle) + " rad, the COM above the pivot)");
    }
    convention.upright_joint_angle = q;
  }
  return convention;
}

// det M(θ) = (M+m)(J + m|r⊥|²) − m²(e·w)² is smallest where w = a×r lines up with the part of
// the cart direction across the axis; refuse a model whose mass matrix is singular there.
void check_mass_matrix(const ModelDescription& model) {
  const CartPoleGeometry g = geometry_from_model(model);
  const double r_perp = g.com_distance_from_axis();
  const double J = g.pole_inertia_about_axis_at_com();
  const Eigen::Vector3d e_perp = g.e_W - g.a_W * g.a_W.dot(g.e_W);
  const double total = g.cart_mass + g.pole_mass;
  const double scale = total * (J + g.pole_mass * r_perp * r_perp);
  const double smallest = scale - g.pole_mass * g.pole_mass * e_perp.squaredNorm() * r_perp * r_perp;
  if (smallest <= kDegenerateRelative * scale) {
    // θ where r⊥ is perpendicular to e⊥, i.e. the pole lies across the cart's travel.
    const Eigen::Vector3d r0 = g.r_W_com(0.0);
    const double theta = angle_about(g.a_W, r0 - g.a_W * g.a_W.dot(r0), g.a_W.cross(e_perp));
    const Link& cart = model.cart();
    throw Error(where(model, cart.source_line, "link '" + cart.name + "'"),
                "the mass matrix is singular at θ = " + format_audit_number(theta) + " rad (det " +
                format_audit_number(smallest) + "): a cart of mass " + format_audit_number(g.cart_mass) +
                " kg carrying a pole with no inertia about its COM axis cannot be accelerated "
                "there; give the cart a mass or the pole an inertia");
  }
}

}  // namespace

void derive_cart_pole(ModelDescription& model) {
  model.cart_body = welded_body(model, model.cart_link);
  model.pole_body = welded_body(model, model.pole_link);
  const Link& pole = model.pole();
  if (!(model.pole_body.mass > 0.0)) {
    throw Error(where(model, pole.source_line, "link '" + pole.name + "'"),
                "the pole (with the links welded to it) has no mass: there is nothing to balance");
  }
  if (!(model.cart_body.mass >= 0.0)) {
    const Link& cart = model.cart();
    throw Error(where(model, cart.source_line, "link '" + cart.name + "'"),
                "the cart's mass must not be negative (got " + format_audit_number(model.cart_body.mass) + " kg)");
  }
  model.pole_angle = find_pole_angle_convention(model);
  check_mass_matrix(model);
}

}  // namespace cartpole
