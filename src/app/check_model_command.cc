#include "src/app/check_model_command.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

#include "src/model/cart_pole_geometry.h"
#include "cartpole/model/urdf_loader.h"
#include "cartpole/core/error.h"
#include "src/core/number_format.h"
#include "cartpole/plant/engine_registry.h"

namespace cartpole {
namespace {

std::string number(double value) { return format_audit_number(value); }

std::string vector3(const Eigen::Vector3d& v) {
  return number(v.x()) + " " + number(v.y()) + " " + number(v.z());
}

// Fixed-axis roll-pitch-yaw as URDF writes it: R = Rz(yaw) Ry(pitch) Rx(roll).
Eigen::Vector3d roll_pitch_yaw(const Eigen::Matrix3d& R) {
  const double pitch = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
  return {std::atan2(R(2, 1), R(2, 2)), pitch, std::atan2(R(1, 0), R(0, 0))};
}

std::string pose_text(const Pose& pose) {
  return "xyz " + vector3(pose.translation) + " m, rpy " + vector3(roll_pitch_yaw(pose.rotation)) +
         " rad";
}

std::string role_of_link(const ModelDescription& model, int link) {
  if (link == model.base_link) return "fixed base (root)";
  if (link == model.cart_link) return "cart";
  if (link == model.pole_link) return "pole";
  return "fixed base (fixed to the root)";
}

void print_links(const ModelDescription& model, std::ostream& out) {
  out << "Links (mass properties in the link frame, inertia about the COM, as the engine uses "
         "them):\n";
  for (size_t l = 0; l < model.links.size(); ++l) {
    const Link& link = model.links[l];
    const int index = static_cast<int>(l);
    out << "  " << link.name << "  [" << role_of_link(model, index) << "]";
    if (!link.inertial) {
      out << "  massless\n";
      continue;
    }
    const Inertial& inertial = *link.inertial;
    const Eigen::Matrix3d& I = inertial.inertia_com;
    out << "\n    mass       " << number(inertial.mass) << " kg\n"
        << "    COM        " << vector3(inertial.com) << " m\n"
        << "    inertia    ixx " << number(I(0, 0)) << "  ixy " << number(I(0, 1)) << "  ixz "
        << number(I(0, 2)) << "  iyy " << number(I(1, 1)) << "  iyz " << number(I(1, 2))
        << "  izz " << number(I(2, 2)) << " kg·m²\n";
    if (index == model.cart_link || index == model.pole_link) {
      const Eigen::Vector3d moments =
          Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I).eigenvalues();
      out << "    principal moments " << vector3(moments) << " kg·m²\n";
    }
  }
}

void print_joints(const ModelDescription& model, std::ostream& out) {
  out << "Joints (origin = joint frame in the parent link frame; axis in the joint frame):\n";
  for (size_t j = 0; j < model.joints.size(); ++j) {
    const Joint& joint = model.joints[j];
    const int index = static_cast<int>(j);
    const std::string role = index == model.cart_joint   ? "  [cart joint]"
                             : index == model.pole_joint ? "  [pole joint]"
                                                         : "";
    out << "  " << joint.name << "  " << to_string(joint.type) << "  "
        << model.links.at(static_cast<size_t>(joint.parent)).name << " -> "
        << model.links.at(static_cast<size_t>(joint.child)).name << role << "\n"
        << "    origin     " << pose_text(joint.origin) << "\n";
    if (joint.type == JointType::fixed) continue;
    out << "    axis       " << vector3(joint.axis);
    if ((joint.axis - joint.axis_in_file).norm() > 0.0) {
      out << "  (normalized from " << vector3(joint.axis_in_file) << ")";
    }
    out << "\n";
    const bool linear = joint.type == JointType::prismatic;
    if (joint.limits) {
      const JointLimits& limits = *joint.limits;
      out << "    limits     " << number(limits.lower) << " .. " << number(limits.upper)
          << (linear ? " m" : " rad") << ", effort " << number(limits.effort)
          << (linear ? " N" : " N·m") << ", velocity " << number(limits.velocity)
          << (linear ? " m/s" : " rad/s") << "\n";
    } else {
      out << "    limits     none (continuous)\n";
    }
  }
}

void print_reduction_and_signs(const ModelDescription& model, std::ostream& out) {
  const CartPoleGeometry g = geometry_from_model(model);
  out << "Cart joint: " << model.cart_joint_description().name << " (moves link "
      << model.cart().name << ")\n"
      << "Pole joint: " << model.pole_joint_description().name << " (moves link "
      << model.pole().name << ")\n"
      << "World-frame reduction (world = frame of the base link '" << model.base().name << "'):\n"
      << "  cart mass M                       " << number(g.cart_mass) << " kg\n"
      << "  pole mass m                       " << number(g.pole_mass) << " kg\n"
      << "  cart direction e_W                " << vector3(g.e_W) << "\n"
      << "  pole axis a_W                     " << vector3(g.a_W) << "\n"
      << "  pivot at x = 0                    " << vector3(g.p_W_pivot0) << " m\n"
      << "  pole COM distance from the axis   " << number(g.com_distance_from_axis()) << " m\n"
      << "  pole inertia about the axis (COM) " << number(g.pole_inertia_about_axis_at_com())
      << " kg·m²\n";
  // Both signs against the cart's own direction e_W, not a world axis: d(COM)/dθ = a_W × r.
  const double lean_rate = g.e_W.dot(g.a_W.cross(g.r_W_com(0.0)));
  const PoleAngleConvention& c = model.pole_angle;
  const Joint& cart_joint = model.cart_joint_description();
  const Joint& pole_joint = model.pole_joint_description();
  out << "Conventions (computed from the model; world +z up, gravity along -z):\n"
      << "  x      the cart joint '" << cart_joint.name << "' coordinate along e_W, m\n"
      << "  theta  the pole angle from upright, rad: pole joint angle q = "
      << number(c.upright_joint_angle) << (c.theta_sign > 0 ? " + theta" : " - theta") << "\n"
      << "  upright at pole joint angle        " << number(c.upright_joint_angle)
      << " rad (the pole COM straight above the pivot)\n"
      << "  +F pushes the cart along           +e_W = " << vector3(g.e_W) << "\n"
      << "  +theta leans the pole toward       +e_W (d(COM . e_W)/d(theta) = " << number(lean_rate)
      << " m/rad at upright)\n"
      << "  u of the paper                     -F\n"
      << "Joint dynamics (both plants; the controller is not told):\n"
      << "  cart joint '" << cart_joint.name << "'  damping " << number(cart_joint.damping)
      << " N·s/m, Coulomb friction " << number(cart_joint.friction) << " N\n"
      << "  pole joint '" << pole_joint.name << "'  damping " << number(pole_joint.damping)
      << " N·m·s/rad, Coulomb friction " << number(pole_joint.friction) << " N·m\n";
  if (cart_joint.limits && cart_joint.limits->effort > 0.0) {
    out << "Actuator: the cart joint's <limit effort> " << number(cart_joint.limits->effort)
        << " N is the default force limit (a scenario's actuator.force_limit replaces it)\n";
  }
}

}  // namespace

void print_model_audit(const ModelDescription& model, std::ostream& out, const PlantRecipe& engine,
                       const PlantSettings& settings) {
  out << "File:  " << model.source_path << "\n"
      << "Robot: " << model.name << "\n";
  print_links(model, out);
  print_joints(model, out);
  print_reduction_and_signs(model, out);
  engine.print_audit(model, settings, out);
}

void add_check_model_command(CLI::App& app) {
  struct Arguments {
    std::string urdf_path;
    ModelLoadOptions options;
    std::string engine = "bullet";
    std::string integrator;  // empty: the engine's default
    double dt = 1e-3;
  };
  auto arguments = std::make_shared<Arguments>();
  CLI::App* command = app.add_subcommand(
      "check-model", "Load a URDF, validate it and print what the plants will use");
  command->add_option("file", arguments->urdf_path, "URDF file")->required();
  command->add_option("--cart-joint", arguments->options.cart_joint_name,
                      "Name of the prismatic cart joint (default: found by structure)");
  command->add_option("--pole-joint", arguments->options.pole_joint_name,
                      "Name of the revolute/continuous pole joint (default: found by structure)");
  command->add_option("--engine", arguments->engine, "Plant engine whose settings are audited (cartpole list engines)")
      ->capture_default_str();
  command->add_option("--integrator", arguments->integrator, "Integrator the audit assumes (default: the engine's)");
  command->add_option("--dt", arguments->dt, "Physics step [s] the audit assumes (1e-09 to 1)")
      ->capture_default_str();
  command->callback([arguments] {
    if (!(arguments->dt >= kMinPhysicsStep && arguments->dt <= kMaxPhysicsStep)) {
      throw Error("--dt: expected a physics step from 1e-09 to 1 s, got " + format_double(arguments->dt));
    }
    const ModelDescription model = load_model(arguments->urdf_path, arguments->options);
    const PlantEngine& engine = engine_registry().get(arguments->engine, SourceLocation{.key = "--engine"});
    // --integrator goes to engines that have the setting; for the others it must stay unset.
    std::vector<Parameter> parameters;
    const bool has_integrator = std::any_of(engine.fields.begin(), engine.fields.end(),
                                            [](const FieldInfo& f) { return f.name == "integrator"; });
    if (has_integrator && !arguments->integrator.empty()) {
      parameters.push_back({"integrator", arguments->integrator, "--integrator", SourceLocation{"", 0, 0, "--integrator", ""}});
    } else if (!arguments->integrator.empty()) {
      throw Error("--integrator: engine '" + engine.name + "' has no integrator setting");
    }
    ParameterList settings_given(parameters);
    const auto recipe = engine.configure(settings_given);
    PlantSettings settings;
    settings.dt = arguments->dt;
    print_model_audit(model, std::cout, *recipe, settings);
  });
}

}  // namespace cartpole
