#include "tests/plant/test_models.h"

namespace cartpole::test {
namespace {

Eigen::Matrix3d rpy(double roll, double pitch, double yaw) {
  // URDF convention: R = Rz(yaw) * Ry(pitch) * Rx(roll).
  return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Pose pose(const Eigen::Vector3d& translation, const Eigen::Matrix3d& rotation) {
  Pose p;
  p.translation = translation;
  p.rotation = rotation;
  return p;
}

Link link(const std::string& name, std::optional<Inertial> inertial) {
  Link l;
  l.name = name;
  l.inertial = std::move(inertial);
  return l;
}

Inertial inertial(double mass, const Eigen::Vector3d& com, const Eigen::Matrix3d& inertia) {
  Inertial i;
  i.mass = mass;
  i.com = com;
  i.inertia_com = inertia;
  return i;
}

Joint joint(const std::string& name, JointType type, int parent, int child, const Pose& origin,
            const Eigen::Vector3d& axis) {
  Joint j;
  j.name = name;
  j.type = type;
  j.parent = parent;
  j.child = child;
  j.origin = origin;
  j.axis = axis.normalized();
  return j;
}

}  // namespace

ModelDescription table1_model() {
  ModelDescription model;
  model.name = "table1_in_code";
  const double M = 0.5, m = 0.2, length = 1.0;
  const double rod = m * length * length / 12.0;
  // Cart: a 0.3 x 0.2 x 0.1 m box.
  const Eigen::Matrix3d cart_inertia =
      Eigen::Vector3d(M / 12 * (0.04 + 0.01), M / 12 * (0.09 + 0.01), M / 12 * (0.09 + 0.04)).asDiagonal();
  model.links = {link("rail", std::nullopt),
                 link("cart", inertial(M, Eigen::Vector3d::Zero(), cart_inertia)),
                 link("pole", inertial(m, Eigen::Vector3d(0, 0, length / 2),
                                       Eigen::Vector3d(rod, rod, 0.0).asDiagonal()))};
  Joint slider = joint("slider", JointType::prismatic, 0, 1, Pose{}, Eigen::Vector3d::UnitX());
  slider.limits = JointLimits{-1e6, 1e6, 100.0, 100.0};
  model.joints = {slider, joint("hinge", JointType::continuous, 1, 2, Pose{}, Eigen::Vector3d::UnitY())};
  model.base_link = 0;
  model.cart_link = 1;
  model.pole_link = 2;
  model.cart_joint = 0;
  model.pole_joint = 1;
  derive_cart_pole(model);
  return model;
}

ModelDescription variant_model() {
  ModelDescription model;
  model.name = "variant_in_code";
  const Eigen::Matrix3d R_cart = rpy(0.2, 0.3, 0.1);
  const Eigen::Matrix3d R_pole = rpy(0.1, -0.4, 0.7);
  model.links = {
      link("world", std::nullopt),
      link("rail", inertial(3.0, Eigen::Vector3d(0.5, 0, 0), Eigen::Matrix3d::Identity())),
      link("cart", inertial(1.1, Eigen::Vector3d(0.03, -0.01, 0.02),
                            R_cart * Eigen::Vector3d(0.01, 0.02, 0.015).asDiagonal() * R_cart.transpose())),
      link("pole", inertial(0.35, Eigen::Vector3d(0.02, -0.01, 0.4),
                            R_pole * Eigen::Vector3d(0.02, 0.021, 0.0005).asDiagonal() * R_pole.transpose())),
  };
  Joint slider = joint("slider", JointType::prismatic, 1, 2,
                       pose(Eigen::Vector3d(0, 0, 0.05), rpy(0.1, 0.0, -0.2)), Eigen::Vector3d(1, 0.2, 0));
  slider.limits = JointLimits{-1e6, 1e6, 100.0, 100.0};
  Joint hinge = joint("hinge", JointType::revolute, 2, 3,
                      pose(Eigen::Vector3d(0.05, 0.02, 0.1), rpy(0.3, -0.2, 1.2)), Eigen::Vector3d(0.1, 1, 0.2));
  hinge.limits = JointLimits{-10.0, 10.0, 10.0, 10.0};
  model.joints = {
      joint("world_to_rail", JointType::fixed, 0, 1,
            pose(Eigen::Vector3d(0.1, -0.2, 0.3), rpy(0.0, 0.05, 0.4)), Eigen::Vector3d::UnitX()),
      slider, hinge};
  model.base_link = 0;
  model.cart_link = 2;
  model.pole_link = 3;
  model.cart_joint = 1;
  model.pole_joint = 2;
  derive_cart_pole(model);
  return model;
}

ModelDescription track_2m_model() {
  ModelDescription model = table1_model();
  model.name = "track_2m_in_code";
  model.joints[0].limits = JointLimits{-2.0, 2.0, 100.0, 100.0};
  derive_cart_pole(model);
  return model;
}

ModelDescription pole_limited_model() {
  ModelDescription model = table1_model();
  model.name = "pole_limited_in_code";
  model.joints[1].type = JointType::revolute;
  model.joints[1].limits = JointLimits{-0.5, 0.5, 100.0, 100.0};
  derive_cart_pole(model);
  return model;
}

}  // namespace cartpole::test
