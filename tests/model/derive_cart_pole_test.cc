// derive_cart_pole(): the welded bodies and the upright convention, on the physical fixtures of
// tests/data/urdf/accepted/ (their refusals are cases of urdf_loader_test's fixture table).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>

#include "src/model/cart_pole_geometry.h"
#include "cartpole/model/model_description.h"
#include "cartpole/model/urdf_loader.h"

namespace cartpole {
namespace {

ModelDescription accepted(const std::string& name) {
  return load_model("tests/data/urdf/accepted/" + name + ".urdf");
}

// What the convention promises for any model: θ = 0 puts the COM straight above the pivot, and
// +θ moves it toward the cart's +direction.
void expect_upright_convention(const ModelDescription& model) {
  const CartPoleGeometry g = geometry_from_model(model);
  const Eigen::Vector3d r = g.r_W_com(0.0);
  const Eigen::Vector3d r_perp = r - g.a_W * g.a_W.dot(r);
  const Eigen::Vector3d up_perp = Eigen::Vector3d::UnitZ() - g.a_W * g.a_W.z();
  EXPECT_NEAR(r_perp.normalized().dot(up_perp.normalized()), 1.0, 1e-12) << model.source_path;
  EXPECT_GT(g.e_W.dot(g.r_W_com(0.01) - g.r_W_com(0.0)), 0.0) << model.source_path;
  // And the kinematics of the model itself (not the geometry) agree at a leaning state.
  const JointState leaning{0.0, 0.0, 0.2, 0.0};
  const Eigen::Isometry3d X_W_pole = link_pose_in_world(model, model.pole_link, leaning);
  EXPECT_LT((X_W_pole * model.pole_body.com - (g.p_W_pivot0 + g.r_W_com(0.2))).norm(), 1e-14);
}

TEST(DeriveCartPole, EveryAcceptedFixtureHasItsUprightAtThetaZero) {
  size_t count = 0;
  for (const auto& entry : std::filesystem::directory_iterator("tests/data/urdf/accepted")) {
    SCOPED_TRACE(entry.path().string());
    expect_upright_convention(load_model(entry.path().string()));
    ++count;
  }
  EXPECT_GE(count, 8u);
}

TEST(DeriveCartPole, ThePaperModelIsUprightAtJointZeroExactly) {
  const ModelDescription model = load_model("models/cartpole.urdf");
  EXPECT_EQ(model.pole_angle.upright_joint_angle, 0.0);
  EXPECT_EQ(model.pole_angle.theta_sign, 1);
}

TEST(DeriveCartPole, ACartAlongYWithAPoleAboutXLeansTowardPlusYForPositiveTheta) {
  const ModelDescription model = accepted("cart_along_y_pole_about_x");
  EXPECT_EQ(model.pole_angle.upright_joint_angle, 0.0);
  EXPECT_EQ(model.pole_angle.theta_sign, -1);  // +q about +x leans the pole toward -y
  const CartPoleGeometry g = geometry_from_model(model);
  EXPECT_TRUE(g.e_W.isApprox(Eigen::Vector3d::UnitY()));
  EXPECT_GT(g.r_W_com(0.1).y(), 0.0);
}

TEST(DeriveCartPole, APoleHangingAtJointZeroIsUprightAtPi) {
  const ModelDescription model = accepted("hanging_at_joint_zero");
  EXPECT_DOUBLE_EQ(std::abs(model.pole_angle.upright_joint_angle), std::numbers::pi);
  EXPECT_EQ(model.pole_angle.theta_sign, 1);
  EXPECT_NEAR(model.pole_angle.theta(0.0), -model.pole_angle.upright_joint_angle, 0.0);
}

TEST(DeriveCartPole, APitchedJointFrameShiftsUpright) {
  const ModelDescription model = accepted("pitched_joint_frame");
  EXPECT_NEAR(model.pole_angle.upright_joint_angle, -0.1, 1e-15);
  EXPECT_EQ(model.pole_angle.theta_sign, 1);
}

TEST(DeriveCartPole, JointDynamicsAreReadFromTheUrdf) {
  const ModelDescription model = accepted("joint_damping_friction");
  EXPECT_EQ(model.cart_joint_description().damping, 0.5);
  EXPECT_EQ(model.cart_joint_description().friction, 0.2);
  EXPECT_EQ(model.pole_joint_description().damping, 0.002);
  EXPECT_EQ(model.pole_joint_description().friction, 0.001);
}

TEST(DeriveCartPole, PointMassesAndMasslessCartsArePhysical) {
  const ModelDescription point = accepted("point_mass_pole");
  EXPECT_EQ(point.pole_body.inertia_com, Eigen::Matrix3d::Zero());
  EXPECT_EQ(point.cart_body.inertia_com, Eigen::Matrix3d::Zero());
  EXPECT_EQ(accepted("massless_cart").cart_body.mass, 0.0);
}

TEST(DeriveCartPole, MasslessFrameLinksChangeNoBody) {
  const ModelDescription model = accepted("massless_tip_and_sensor_links");
  EXPECT_EQ(model.links.size(), 5u);
  EXPECT_EQ(model.pole_body.mass, 0.2);
  EXPECT_EQ(model.cart_body.mass, 0.5);
  EXPECT_EQ(model.body_of_link(model.find_link("pole_tip")), model.pole_link);
  EXPECT_EQ(model.body_of_link(model.find_link("encoder")), model.cart_link);
  EXPECT_EQ(model.body_of_link(model.base_link), model.base_link);
}

TEST(DeriveCartPole, AWeldedTipMassJoinsThePoleByTheParallelAxisTheorem) {
  const ModelDescription model = accepted("tip_mass_welded_to_pole");
  const Inertial& pole = model.pole_body;
  EXPECT_DOUBLE_EQ(pole.mass, 0.25);
  EXPECT_NEAR(pole.com.z(), (0.2 * 0.5 + 0.05 * 1.0) / 0.25, 1e-15);
  const double ixx = 0.0166667 + 0.2 * 0.1 * 0.1 + 0.00001 + 0.05 * 0.4 * 0.4;
  EXPECT_NEAR(pole.inertia_com(0, 0), ixx, 1e-15);
  EXPECT_NEAR(pole.inertia_com(1, 1), ixx, 1e-15);
  EXPECT_NEAR(pole.inertia_com(2, 2), 0.00001 + 0.00001, 1e-15);
}

}  // namespace
}  // namespace cartpole
