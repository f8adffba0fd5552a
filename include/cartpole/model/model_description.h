// The immutable description of a cart-pole model, built from a URDF by load_model() after
// validation. Poses use Drake's monogram style: X_PC is the pose of frame C in frame P.
#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

namespace cartpole {

struct Pose {
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();  // m
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Isometry3d isometry() const {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear() = rotation;
    X.translation() = translation;
    return X;
  }
};

// Mass properties of a link, in the link frame.
struct Inertial {
  double mass = 0.0;                                        // kg
  Eigen::Vector3d com = Eigen::Vector3d::Zero();            // m, COM in the link frame
  Eigen::Matrix3d inertia_com = Eigen::Matrix3d::Zero();    // kg·m², about the COM, link-frame axes
};

struct Material {
  std::string name;
  Eigen::Vector4d rgba{0.7, 0.7, 0.7, 1.0};
};

struct Geometry {
  enum class Type { box, cylinder, sphere, mesh };
  Type type = Type::box;
  Eigen::Vector3d box_size = Eigen::Vector3d::Zero();  // m, full extents
  double radius = 0.0;                                 // m (cylinder, sphere)
  double length = 0.0;                                 // m (cylinder, along its local z)
  std::string mesh_filename;                           // mesh only, as written in the URDF
  Eigen::Vector3d mesh_scale = Eigen::Vector3d::Ones();
};

struct Visual {
  Pose origin;  // X_LV: visual frame in the link frame
  Geometry geometry;
  Material material;
};

struct Link {
  std::string name;
  std::optional<Inertial> inertial;  // absent on massless links
  std::vector<Visual> visuals;
  int source_line = 0;  // line of <link> in the URDF, 0 if unknown
};

// Limits at or beyond this distance from zero describe an unbounded joint (e.g. the +-1e6 m rail:
// a URDF prismatic joint must state some limit): no constraint is created for them.
inline constexpr double kUnboundedJointLimit = 1e5;  // m or rad

enum class JointType { fixed, prismatic, revolute, continuous };
// The URDF spelling: "fixed", "prismatic", "revolute", "continuous".
const char* to_string(JointType type);

struct JointLimits {
  double lower = 0.0;     // m or rad
  double upper = 0.0;     // m or rad
  double effort = 0.0;    // N or N·m (URDF <limit effort>)
  double velocity = 0.0;  // m/s or rad/s (URDF <limit velocity>)
};

struct Joint {
  std::string name;
  JointType type = JointType::fixed;
  int parent = -1;  // index into ModelDescription::links
  int child = -1;   // index into ModelDescription::links
  Pose origin;      // X_PJ: joint frame (= child link frame at q = 0) in the parent link frame
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();  // unit, in the joint frame
  Eigen::Vector3d axis_in_file = Eigen::Vector3d::UnitX();  // <axis xyz> as written (not normalized)
  std::optional<JointLimits> limits;  // position limits are enforced for prismatic/revolute
  // URDF <dynamics>: viscous damping (N·s/m or N·m·s/rad) and Coulomb friction (N or N·m) of the
  // joint, both >= 0; scenario model_overrides may replace them.
  double damping = 0.0;
  double friction = 0.0;
  int source_line = 0;
};

// How θ, the pole angle from upright, maps to the pole joint's own coordinate q:
//   q = upright_joint_angle + theta_sign * θ.
// Upright is the joint angle at which the pole's COM is straight above the pivot (world +z up,
// gravity along -z); θ > 0 leans the pole toward the cart joint's +direction. Computed from the
// model by derive_cart_pole(); for the paper's model it is q = θ exactly.
struct PoleAngleConvention {
  double upright_joint_angle = 0.0;  // rad, in the joint's coordinate
  int theta_sign = 1;                // +1 or -1
  double joint_angle(double theta) const { return upright_joint_angle + theta_sign * theta; }
  double theta(double joint_angle) const { return theta_sign * (joint_angle - upright_joint_angle); }
};

// A cart-pole: a fixed base (one link or a chain of links joined by fixed joints), a cart on a
// prismatic joint, and a pole on a revolute or continuous joint attached to the cart. Links welded
// (by fixed joints) to the cart or pole ride with it: their mass is part of that body.
struct ModelDescription {
  std::string source_path;  // the URDF file it was loaded from
  std::string name;         // <robot name>
  std::vector<Link> links;
  std::vector<Joint> joints;

  int base_link = -1;   // the root link (fixed to the world)
  int cart_link = -1;
  int pole_link = -1;
  int cart_joint = -1;  // prismatic
  int pole_joint = -1;  // revolute or continuous

  // Derived by derive_cart_pole() from the links and joints above (never edited by hand):
  Inertial cart_body;  // the cart link and every link welded to it, in the cart link's frame
  Inertial pole_body;  // the pole link and every link welded to it, in the pole link's frame
  PoleAngleConvention pole_angle;

  const Link& base() const { return links.at(static_cast<size_t>(base_link)); }
  const Link& cart() const { return links.at(static_cast<size_t>(cart_link)); }
  const Link& pole() const { return links.at(static_cast<size_t>(pole_link)); }
  const Joint& cart_joint_description() const { return joints.at(static_cast<size_t>(cart_joint)); }
  const Joint& pole_joint_description() const { return joints.at(static_cast<size_t>(pole_joint)); }
  // The ends of the cart's track (m): the cart joint's limits, -inf/+inf where it has none or
  // they are at or beyond kUnboundedJointLimit.
  double track_lower() const;
  double track_upper() const;
  // Index of the link with this name, or -1.
  int find_link(const std::string& link_name) const;
  // The body a link moves with: cart_link, pole_link, or base_link for the fixed base chain.
  int body_of_link(int link) const;
};

// Fills cart_body, pole_body and pole_angle from the links and joints, after loading and after
// every change to masses or frames (model_overrides). Throws cartpole::Error, naming the file,
// link or joint and the reason, for a model that is not a physical, controllable cart-pole: a
// massless pole, a pole axis along gravity, a COM on the pole axis (no upright), a pole swinging
// across the cart's travel, joint limits that exclude upright, a mass matrix singular at some θ.
void derive_cart_pole(ModelDescription& model);

}  // namespace cartpole
