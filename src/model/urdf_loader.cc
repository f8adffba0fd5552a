#include "cartpole/model/urdf_loader.h"

#include <algorithm>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "cartpole/core/error.h"
#include "src/core/input_file.h"
#include "src/model/urdf_source_checks.h"
#include "src/model/urdf_source_map.h"
#include "src/model/urdfdom_parse.h"
#include "cartpole/core/name_lists.h"

namespace cartpole {
namespace {

// Principal moments may sit exactly on the triangle inequality (a lamina); allow the rounding of
// decimals written in a file.
constexpr double kTriangleInequalityRelativeTolerance = 1e-9;

std::string read_text_file(const std::string& path) { return read_input_file(path, "URDF file"); }

std::string format_number(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.9g", value);
  return buffer;
}

std::string format_vector(const Eigen::Vector3d& v) {
  return format_number(v.x()) + " " + format_number(v.y()) + " " + format_number(v.z());
}

// urdfdom's messages name elements in brackets ("joint [slide]", "Link [cart]"): the first such
// name that is a link or joint of the file gives the line of the error.
int line_from_urdfdom_messages(const UrdfSourceMap& source, const std::vector<std::string>& messages) {
  for (const std::string& message : messages) {
    for (size_t open = message.find('['); open != std::string::npos;
         open = message.find('[', open + 1)) {
      const size_t close = message.find(']', open);
      if (close == std::string::npos) break;
      const std::string name = message.substr(open + 1, close - open - 1);
      for (const std::string tag : {"joint", "link"}) {
        if (source.find(tag, name) != nullptr) return source.line_of(tag, name);
      }
    }
  }
  return 0;
}

Pose to_pose(const urdf::Pose& urdf_pose) {
  Pose pose;
  pose.translation = {urdf_pose.position.x, urdf_pose.position.y, urdf_pose.position.z};
  // urdfdom turns rpy into a quaternion (fixed axes: roll about x, then pitch about y, then yaw
  // about z, R = Rz(yaw) Ry(pitch) Rx(roll)).
  pose.rotation = Eigen::Quaterniond(urdf_pose.rotation.w, urdf_pose.rotation.x,
                                     urdf_pose.rotation.y, urdf_pose.rotation.z)
                      .normalized()
                      .toRotationMatrix();
  return pose;
}

Geometry to_geometry(const urdf::Geometry& urdf_geometry) {
  Geometry geometry;
  switch (urdf_geometry.type) {
    case urdf::Geometry::BOX: {
      const auto& box = static_cast<const urdf::Box&>(urdf_geometry);
      geometry.type = Geometry::Type::box;
      geometry.box_size = {box.dim.x, box.dim.y, box.dim.z};
      break;
    }
    case urdf::Geometry::CYLINDER: {
      const auto& cylinder = static_cast<const urdf::Cylinder&>(urdf_geometry);
      geometry.type = Geometry::Type::cylinder;
      geometry.radius = cylinder.radius;
      geometry.length = cylinder.length;
      break;
    }
    case urdf::Geometry::SPHERE: {
      geometry.type = Geometry::Type::sphere;
      geometry.radius = static_cast<const urdf::Sphere&>(urdf_geometry).radius;
      break;
    }
    case urdf::Geometry::MESH: {
      const auto& mesh = static_cast<const urdf::Mesh&>(urdf_geometry);
      geometry.type = Geometry::Type::mesh;
      geometry.mesh_filename = mesh.filename;
      geometry.mesh_scale = {mesh.scale.x, mesh.scale.y, mesh.scale.z};
      break;
    }
  }
  return geometry;
}

class ModelBuilder {
 public:
  ModelBuilder(const UrdfSourceMap& source, const urdf::ModelInterface& urdf)
      : source_(source), urdf_(urdf) {}

  ModelDescription build(const ModelLoadOptions& options) {
    model_.source_path = source_.path();
    model_.name = urdf_.getName();
    for (const SourceEntity& entity : source_.entities()) {
      if (entity.tag == "link") model_.links.push_back(build_link(entity.name));
    }
    for (const SourceEntity& entity : source_.entities()) {
      if (entity.tag == "joint") model_.joints.push_back(build_joint(entity.name));
    }
    resolve_structure(options);
    check_moving_link_inertials();
    derive_cart_pole(model_);
    return model_;
  }

 private:
  SourceLocation at_link(const std::string& name, const std::string& child_path = "") const {
    return source_.at(source_.line_of("link", name, child_path), "link '" + name + "'");
  }
  SourceLocation at_joint(const std::string& name, const std::string& child_path = "") const {
    return source_.at(source_.line_of("joint", name, child_path), "joint '" + name + "'");
  }
  const Joint& joint(int index) const { return model_.joints.at(static_cast<size_t>(index)); }
  const std::string& link_name(int index) const {
    return model_.links.at(static_cast<size_t>(index)).name;
  }

  Link build_link(const std::string& name) {
    const urdf::LinkConstSharedPtr urdf_link = urdf_.getLink(name);
    if (!urdf_link) throw Error(at_link(name), "urdfdom did not load this link");
    Link link;
    link.name = name;
    link.source_line = source_.line_of("link", name);
    if (urdf_link->inertial) link.inertial = build_inertial(name, *urdf_link->inertial);
    for (const urdf::VisualSharedPtr& urdf_visual : urdf_link->visual_array) {
      if (!urdf_visual || !urdf_visual->geometry) continue;
      Visual visual;
      visual.origin = to_pose(urdf_visual->origin);
      visual.geometry = to_geometry(*urdf_visual->geometry);
      if (urdf_visual->material) {
        const urdf::Color& c = urdf_visual->material->color;
        visual.material.name = urdf_visual->material->name;
        visual.material.rgba = {c.r, c.g, c.b, c.a};
      }
      link.visuals.push_back(visual);
    }
    return link;
  }

  // Mass must be >= 0 (0 is a massless link: a frame, a sensor, a tip); with mass, the inertia
  // must be physical. Zero inertia is physical: a point mass, or a link that only slides.
  Inertial build_inertial(const std::string& name, const urdf::Inertial& urdf_inertial) const {
    const double mass = urdf_inertial.mass;
    if (!(mass >= 0.0)) {
      throw Error(at_link(name, "inertial/mass"), "mass must be positive (got " +
                  format_number(mass) + " kg)");
    }
    Eigen::Matrix3d I_inertial;
    I_inertial << urdf_inertial.ixx, urdf_inertial.ixy, urdf_inertial.ixz,  //
        urdf_inertial.ixy, urdf_inertial.iyy, urdf_inertial.iyz,              //
        urdf_inertial.ixz, urdf_inertial.iyz, urdf_inertial.izz;
    if (mass > 0.0) check_inertia(name, I_inertial);
    const Pose X_L_inertial = to_pose(urdf_inertial.origin);
    Inertial inertial;
    inertial.mass = mass;
    inertial.com = X_L_inertial.translation;
    // The URDF gives the inertia in the <inertial><origin> frame; the engine wants link axes.
    inertial.inertia_com = X_L_inertial.rotation * I_inertial * X_L_inertial.rotation.transpose();
    return inertial;
  }

  void check_inertia(const std::string& name, const Eigen::Matrix3d& I) const {
    const Eigen::Vector3d moments = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I).eigenvalues();
    const std::string found = "principal moments " + format_vector(moments) +
                              " kg·m² from ixx=" + format_number(I(0, 0)) + " ixy=" +
                              format_number(I(0, 1)) + " ixz=" + format_number(I(0, 2)) +
                              " iyy=" + format_number(I(1, 1)) + " iyz=" + format_number(I(1, 2)) +
                              " izz=" + format_number(I(2, 2));
    const double largest = std::max(std::abs(moments(2)), 1e-300);
    if (!I.allFinite() || !(moments(0) >= -kTriangleInequalityRelativeTolerance * largest)) {
      throw Error(at_link(name, "inertial/inertia"),
                  "inertia must be symmetric positive semi-definite (got " + found + ")");
    }
    // Ascending order: only the largest moment can exceed the sum of the other two.
    if (moments(0) + moments(1) < moments(2) * (1.0 - kTriangleInequalityRelativeTolerance)) {
      throw Error(at_link(name, "inertial/inertia"),
                  "principal moments must satisfy the triangle inequality I1 + I2 >= I3 (got " +
                  found + ")");
    }
  }

  Joint build_joint(const std::string& name) const {
    const urdf::JointConstSharedPtr urdf_joint = urdf_.getJoint(name);
    if (!urdf_joint) throw Error(at_joint(name), "urdfdom did not load this joint");
    Joint joint;
    joint.name = name;
    joint.source_line = source_.line_of("joint", name);
    switch (urdf_joint->type) {
      case urdf::Joint::FIXED: joint.type = JointType::fixed; break;
      case urdf::Joint::PRISMATIC: joint.type = JointType::prismatic; break;
      case urdf::Joint::REVOLUTE: joint.type = JointType::revolute; break;
      case urdf::Joint::CONTINUOUS: joint.type = JointType::continuous; break;
      default:  // check_urdf_source refuses these with their line first
        throw Error(at_joint(name),
                    "unsupported joint type (expected fixed, prismatic, revolute or continuous)");
    }
    joint.parent = model_.find_link(urdf_joint->parent_link_name);
    joint.child = model_.find_link(urdf_joint->child_link_name);
    joint.origin = to_pose(urdf_joint->parent_to_joint_origin_transform);
    if (joint.type != JointType::fixed) {
      joint.axis_in_file = {urdf_joint->axis.x, urdf_joint->axis.y, urdf_joint->axis.z};
      const double norm = joint.axis_in_file.norm();
      if (!(norm > 0.0) || !std::isfinite(norm)) {
        throw Error(at_joint(name, "axis"), "axis must be non-zero (got " +
                    format_vector(joint.axis_in_file) + ")");
      }
      joint.axis = joint.axis_in_file / norm;
    }
    if ((joint.type == JointType::prismatic || joint.type == JointType::revolute) &&
        urdf_joint->limits) {
      const urdf::JointLimits& limits = *urdf_joint->limits;
      const std::string unit = joint.type == JointType::prismatic ? " m" : " rad";
      if (!(limits.lower < limits.upper)) {
        throw Error(at_joint(name, "limit"), "<limit> lower must be below upper (got lower=" +
                    format_number(limits.lower) + unit + ", upper=" + format_number(limits.upper) +
                    unit + ")");
      }
      if (!(limits.effort >= 0.0) || !(limits.velocity >= 0.0)) {
        throw Error(at_joint(name, "limit"),
                    "<limit> effort and velocity must be non-negative (got effort=" +
                    format_number(limits.effort) + ", velocity=" + format_number(limits.velocity) +
                    ")");
      }
      joint.limits = JointLimits{limits.lower, limits.upper, limits.effort, limits.velocity};
    }
    // A continuous joint has no position limits (urdfdom may still carry effort/velocity).
    if (urdf_joint->dynamics) {
      joint.damping = urdf_joint->dynamics->damping;
      joint.friction = urdf_joint->dynamics->friction;
      const char* unit = joint.type == JointType::prismatic ? " (N·s/m and N)" : " (N·m·s/rad and N·m)";
      for (const auto& [field, value] :
           {std::pair{"damping", joint.damping}, std::pair{"friction", joint.friction}}) {
        if (!(value >= 0.0) || !std::isfinite(value)) {
          throw Error(at_joint(name, "dynamics"), std::string("<dynamics ") + field +
                      "> must be a finite number >= 0" + unit + " (got " + format_number(value) + ")");
        }
      }
    }
    if (urdf_joint->mimic) {
      throw Error(at_joint(name, "mimic"), "<mimic> is not supported (found mimic of joint '" +
                  urdf_joint->mimic->joint_name + "')");
    }
    return joint;
  }

  std::string joint_list() const {
    std::vector<std::string> items;
    for (const Joint& j : model_.joints) items.push_back(j.name + " (" + to_string(j.type) + ")");
    return items.empty() ? "none" : join(items, ", ");
  }

  int parent_joint_of(int link) const {
    for (size_t j = 0; j < model_.joints.size(); ++j) {
      if (model_.joints[j].child == link) return static_cast<int>(j);
    }
    return -1;
  }

  // The cart or pole joint: by name if given, else the only joint of the wanted kind.
  int select_joint(const std::string& role, const std::string& wanted_name,
                   const std::string& option, const std::string& expected,
                   bool (*is_expected)(JointType)) const {
    if (!wanted_name.empty()) {
      for (size_t j = 0; j < model_.joints.size(); ++j) {
        if (model_.joints[j].name != wanted_name) continue;
        if (!is_expected(model_.joints[j].type)) {
          throw Error(at_joint(wanted_name), "named as the " + role + " joint but is " +
                      to_string(model_.joints[j].type) + " (expected " + expected + ")");
        }
        return static_cast<int>(j);
      }
      throw Error(source_.path() + ": no joint named '" + wanted_name + "' for the " + role +
                  " joint (joints: " + joint_list() + ")");
    }
    std::vector<std::string> names;
    int found = -1;
    for (size_t j = 0; j < model_.joints.size(); ++j) {
      if (!is_expected(model_.joints[j].type)) continue;
      names.push_back(model_.joints[j].name);
      found = static_cast<int>(j);
    }
    if (names.empty()) {
      throw Error(source_.path() + ": no " + expected + " joint found for the " + role +
                  " (joints: " + joint_list() + ")");
    }
    if (names.size() > 1) {
      throw Error(source_.path() + ": found " + std::to_string(names.size()) + " " + expected +
                  " joints: " + join(names, ", ") + "; name one with " + option +
                  " (this version supports exactly one)");
    }
    return found;
  }

  void resolve_structure(const ModelLoadOptions& options) {
    std::vector<int> roots;
    for (size_t l = 0; l < model_.links.size(); ++l) {
      if (parent_joint_of(static_cast<int>(l)) < 0) roots.push_back(static_cast<int>(l));
    }
    if (roots.size() != 1) {  // urdfdom refuses these files first; kept for a clear message
      std::vector<std::string> names;
      for (int r : roots) names.push_back(link_name(r));
      throw Error(source_.path() + ": expected exactly one root link, found " +
                  std::to_string(roots.size()) + ": " + join(names, ", "));
    }
    model_.base_link = roots.front();
    // The base chain: the root and every link joined to it by fixed joints.
    std::vector<bool> in_base(model_.links.size(), false);
    in_base[static_cast<size_t>(model_.base_link)] = true;
    for (bool grew = true; grew;) {
      grew = false;
      for (const Joint& j : model_.joints) {
        if (j.type == JointType::fixed && in_base[static_cast<size_t>(j.parent)] &&
            !in_base[static_cast<size_t>(j.child)]) {
          in_base[static_cast<size_t>(j.child)] = true;
          grew = true;
        }
      }
    }

    model_.cart_joint = select_joint(
        "cart", options.cart_joint_name, "cart_joint_name (--cart-joint)", "prismatic",
        [](JointType t) { return t == JointType::prismatic; });
    model_.pole_joint = select_joint(
        "pole", options.pole_joint_name, "pole_joint_name (--pole-joint)", "revolute/continuous",
        [](JointType t) { return t == JointType::revolute || t == JointType::continuous; });
    const Joint& cart_joint = joint(model_.cart_joint);
    const Joint& pole_joint = joint(model_.pole_joint);
    model_.cart_link = cart_joint.child;
    model_.pole_link = pole_joint.child;

    for (size_t j = 0; j < model_.joints.size(); ++j) {
      const Joint& extra = model_.joints[j];
      if (extra.type == JointType::fixed || static_cast<int>(j) == model_.cart_joint ||
          static_cast<int>(j) == model_.pole_joint) {
        continue;
      }
      throw Error(at_joint(extra.name), std::string("extra moving joint (") + to_string(extra.type) +
                  ") is not supported: this version models exactly one cart joint ('" +
                  cart_joint.name + "') and one pole joint ('" + pole_joint.name + "')");
    }
    if (!in_base[static_cast<size_t>(cart_joint.parent)]) {
      throw Error(at_joint(cart_joint.name, "parent"),
                  "the cart joint's parent must be the fixed base (link '" +
                  link_name(model_.base_link) + "' or a link fixed to it), found link '" +
                  link_name(cart_joint.parent) + "'");
    }
    // The pole may hang from a link welded to the cart (a mount, a bracket).
    int pole_parent_carrier = pole_joint.parent;
    while (pole_parent_carrier != model_.cart_link && !in_base[static_cast<size_t>(pole_parent_carrier)] &&
           parent_joint_of(pole_parent_carrier) >= 0 &&
           joint(parent_joint_of(pole_parent_carrier)).type == JointType::fixed) {
      pole_parent_carrier = joint(parent_joint_of(pole_parent_carrier)).parent;
    }
    if (pole_parent_carrier != model_.cart_link) {
      throw Error(at_joint(pole_joint.name, "parent"), "the pole joint's parent must be the cart link '" +
                  link_name(model_.cart_link) + "' (child of cart joint '" + cart_joint.name +
                  "') or a link welded to it, found link '" + link_name(pole_joint.parent) + "'");
    }
    // A massless <inertial> on the base is the same as none.
    for (size_t l = 0; l < model_.links.size(); ++l) {
      Link& link = model_.links[l];
      if (in_base[l] && link.inertial && link.inertial->mass == 0.0) link.inertial.reset();
    }
  }

  // Every link on the cart or the pole (the moving link and the links welded to it) may be
  // massless, but the body as a whole needs mass given somewhere: there is no default mass.
  void check_moving_link_inertials() const {
    for (const int index : {model_.cart_link, model_.pole_link}) {
      bool has_inertial = false;
      std::vector<int> body{index};
      for (size_t next = 0; next < body.size(); ++next) {
        const Link& link = model_.links.at(static_cast<size_t>(body[next]));
        has_inertial = has_inertial || link.inertial.has_value();
        for (const Joint& j : model_.joints) {
          if (j.type == JointType::fixed && j.parent == body[next]) body.push_back(j.child);
        }
      }
      const Link& link = model_.links.at(static_cast<size_t>(index));
      if (!has_inertial) {
        throw Error(at_link(link.name), "a moving link needs an <inertial> with its mass (found no "
                    "<inertial> on it or on a link welded to it; there is no default mass)");
      }
    }
  }

  const UrdfSourceMap& source_;
  const urdf::ModelInterface& urdf_;
  ModelDescription model_;
};

}  // namespace

ModelDescription load_model(const std::string& urdf_path, const ModelLoadOptions& options) {
  const std::string xml_text = read_text_file(urdf_path);
  const UrdfSourceMap source = UrdfSourceMap::scan(urdf_path, xml_text);
  // A xacro file is a URDF template: its macros and properties mean nothing to a URDF parser,
  // which would report missing joints or links instead of the real reason.
  // (Only its elements: an expanded URDF may keep the xmlns:xacro declaration.)
  const std::size_t at = xml_text.find("<xacro:");
  if (at != std::string::npos) {
    const int line = 1 + static_cast<int>(std::count(xml_text.begin(), xml_text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
    const std::size_t name_end = xml_text.find_first_of(" \t\r\n/>", at + 7);
    throw Error(source.at(line), "this is a xacro file (element " + xml_text.substr(at, name_end - at) +
                ">), a template of a URDF: expand it first, e.g. `xacro " +
                std::filesystem::path(urdf_path).filename().string() + " > robot.urdf` (ROS's xacro), and load the .urdf");
  }
  const UrdfdomParse parsed = parse_with_urdfdom(xml_text);
  const std::string urdfdom_says =
      parsed.errors.empty() ? "" : " [urdfdom: " + join(parsed.errors, "; ") + "]";
  try {
    check_urdf_source(source);
  } catch (const Error& e) {
    throw Error(e.what() + urdfdom_says);
  }
  if (!parsed.ok()) {
    throw Error(source.at(line_from_urdfdom_messages(source, parsed.errors)),
                "urdfdom could not load the model: " +
                (parsed.errors.empty() ? std::string("no reason given") : join(parsed.errors, "; ")));
  }
  return ModelBuilder(source, *parsed.model).build(options);
}

}  // namespace cartpole
