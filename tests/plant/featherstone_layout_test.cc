#include "src/plant/featherstone_layout.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "cartpole/core/error.h"
#include "src/model/cart_pole_geometry.h"
#include "tests/plant/test_models.h"

namespace cartpole {
namespace {

using ::testing::HasSubstr;

TEST(PrincipalFrame, DiagonalizesARotatedInertiaWithARightHandedFrame) {
  const ModelDescription model = test::variant_model();
  for (const int link : {model.cart_link, model.pole_link}) {
    const Inertial& inertial = *model.links[static_cast<size_t>(link)].inertial;
    const PrincipalFrame frame = principal_frame(inertial);
    const Eigen::Matrix3d R = frame.X_LB.linear();
    EXPECT_NEAR(R.determinant(), 1.0, 1e-12);
    EXPECT_LT((R * R.transpose() - Eigen::Matrix3d::Identity()).norm(), 1e-12);
    EXPECT_LT((R * frame.moments.asDiagonal() * R.transpose() - inertial.inertia_com).norm(), 1e-14);
    EXPECT_EQ(frame.X_LB.translation(), inertial.com);
  }
}

TEST(FeatherstoneLayout, ReproducesTheModelKinematicsAtTheReferenceConfiguration) {
  // Walking the Bullet offsets from the base must land on the model's pole COM, and the joint
  // axes in the body frames must map to the model's world axes.
  const ModelDescription model = test::variant_model();
  const FeatherstoneLayout layout = featherstone_layout(model);
  const CartPoleGeometry geometry = geometry_from_model(model);
  const Eigen::Matrix3d R_W_cartB = layout.cart.rot_parent_to_this.toRotationMatrix().transpose();
  const Eigen::Vector3d p_W_cart_com = layout.cart.parent_com_to_pivot + R_W_cartB * layout.cart.pivot_to_com_B;
  const Eigen::Matrix3d R_W_poleB = R_W_cartB * layout.pole.rot_parent_to_this.toRotationMatrix().transpose();
  const Eigen::Vector3d p_W_pole_com =
      p_W_cart_com + R_W_cartB * layout.pole.parent_com_to_pivot + R_W_poleB * layout.pole.pivot_to_com_B;
  // Bullet's reference configuration is joint angle 0, which is θ = theta(0) from upright.
  const Eigen::Vector3d expected_pole_com =
      geometry.p_W_pivot0 + geometry.r_W_com(model.pole_angle.theta(0.0));
  EXPECT_LT((p_W_pole_com - expected_pole_com).norm(), 1e-14);
  EXPECT_LT((R_W_cartB * layout.cart.joint_axis_B - geometry.e_W).norm(), 1e-14);
  EXPECT_LT((model.pole_angle.theta_sign * R_W_poleB * layout.pole.joint_axis_B - geometry.a_W).norm(), 1e-14);
  EXPECT_DOUBLE_EQ(layout.cart.mass, 1.1);
  EXPECT_DOUBLE_EQ(layout.pole.mass, 0.35);
  EXPECT_FALSE(layout.track_limits.has_value());
}

TEST(FeatherstoneLayout, FiniteTrackOnlyWithinTheUnboundedThreshold) {
  EXPECT_FALSE(featherstone_layout(test::table1_model()).track_limits.has_value());
  const FeatherstoneLayout track = featherstone_layout(test::track_2m_model());
  ASSERT_TRUE(track.track_limits.has_value());
  EXPECT_EQ(track.track_limits->lower, -2.0);
  EXPECT_EQ(track.track_limits->upper, 2.0);
}

void expect_layout_error(const ModelDescription& model, const std::string& fragment) {
  try {
    featherstone_layout(model);
    ADD_FAILURE() << "expected cartpole::Error containing '" << fragment << "'";
  } catch (const Error& error) {
    EXPECT_THAT(error.what(), HasSubstr(fragment));
  }
}

TEST(FeatherstoneLayout, RejectsWhatTheMultibodyCannotRepresent) {
  {
    ModelDescription model = test::table1_model();
    model.cart_body.mass = -1.0;
    expect_layout_error(model, "model 'table1_in_code': link 'cart': mass (with the links welded to it) "
                               "must be finite and >= 0 kg (got -1.000000)");
  }
  {
    ModelDescription model = test::table1_model();
    model.source_path = "models/x.urdf";
    model.links[2].source_line = 23;
    model.pole_body.mass = -1.0;
    expect_layout_error(model, "models/x.urdf:23: link 'pole': mass (with the links welded to it) must be "
                               "finite and >= 0 kg (got -1.000000)");
  }
  {
    ModelDescription model = test::table1_model();
    model.pole_body.inertia_com(0, 0) = -1.0;
    expect_layout_error(model, "link 'pole': inertia must be positive semi-definite");
  }
  {
    ModelDescription model = test::table1_model();
    model.pole_body.inertia_com(0, 1) = 0.1;
    expect_layout_error(model, "link 'pole': inertia must be a finite symmetric matrix");
  }
  {
    ModelDescription model = test::table1_model();
    model.joints[1].axis = Eigen::Vector3d(0, 2, 0);
    expect_layout_error(model, "joint 'hinge': axis must be a unit vector (got 0 2 0)");
  }
  {
    ModelDescription model = test::table1_model();
    model.joints[0].type = JointType::revolute;
    expect_layout_error(model, "joint 'slider': the cart joint must be prismatic");
  }
  {
    ModelDescription model = test::track_2m_model();
    model.joints[0].limits->lower = 3.0;
    expect_layout_error(model, "joint 'slider': limit lower must be < upper");
  }
  {
    ModelDescription model = test::table1_model();
    model.pole_joint = 5;
    expect_layout_error(model, "ModelDescription.pole_joint must index one of the 2 entries (got 5)");
  }
}

}  // namespace
}  // namespace cartpole
