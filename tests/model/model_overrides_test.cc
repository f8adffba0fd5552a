// model_overrides: every refusal names the override's `where` and the reason; accepted overrides
// change the link or joint and the derived cart-pole (bodies, upright convention, geometry).
#include "src/model/model_overrides.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "cartpole/core/error.h"
#include "src/model/cart_pole_geometry.h"
#include "cartpole/model/urdf_loader.h"

namespace cartpole {
namespace {

using ::testing::HasSubstr;

ModelDescription paper_model() { return load_model("models/cartpole.urdf"); }

LinkOverride link_override(const std::string& name) {
  LinkOverride o;
  o.link = name;
  o.where = "s.yaml:3: model_overrides.links." + name;
  o.mass_where = o.where + ".mass";
  o.com_where = o.where + ".com";
  return o;
}

JointOverride joint_override(const std::string& name) {
  JointOverride o;
  o.joint = name;
  o.where = "s.yaml:7: model_overrides.joints." + name;
  o.damping_where = o.where + ".damping";
  o.friction_where = o.where + ".friction";
  return o;
}

ModelOverrides overrides_of(std::vector<LinkOverride> links, std::vector<JointOverride> joints = {}) {
  ModelOverrides o;
  o.where = "s.yaml:2: model_overrides";
  o.links = std::move(links);
  o.joints = std::move(joints);
  return o;
}

std::string error_of(const ModelOverrides& overrides, ModelDescription model = paper_model()) {
  try {
    apply_model_overrides(model, overrides);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(ModelOverrides, HeavierPoleChangesThePoleBodyAndTheGeometry) {
  ModelDescription model = paper_model();
  LinkOverride pole = link_override("pole");
  pole.mass = 0.3;
  pole.com = Eigen::Vector3d(0, 0, 0.6);
  const std::vector<ModelOverrideChange> changes = apply_model_overrides(model, overrides_of({pole}));
  EXPECT_EQ(model.pole_body.mass, 0.3);
  EXPECT_EQ(model.pole_body.com, Eigen::Vector3d(0, 0, 0.6));
  EXPECT_EQ(model.pole().inertial->mass, 0.3);
  const CartPoleGeometry g = geometry_from_model(model);
  EXPECT_EQ(g.pole_mass, 0.3);
  EXPECT_NEAR(g.com_distance_from_axis(), 0.6, 1e-15);
  ASSERT_EQ(changes.size(), 2u);
  EXPECT_EQ(changes[0].audit_line(), "link 'pole' mass 0.2 -> 0.3 kg (model_overrides)");
  EXPECT_EQ(changes[1].audit_line(), "link 'pole' com 0 0 0.5 -> 0 0 0.6 m (model_overrides)");
  EXPECT_EQ(model_override_audit_lines(changes).size(), 2u);
}

TEST(ModelOverrides, InertiaEntriesReplaceOnlyThemselves) {
  ModelDescription model = paper_model();
  LinkOverride pole = link_override("pole");
  pole.inertia = {{"iyy", 0.02, pole.where + ".inertia.iyy"}, {"ixx", 0.02, pole.where + ".inertia.ixx"}};
  const auto changes = apply_model_overrides(model, overrides_of({pole}));
  EXPECT_EQ(model.pole_body.inertia_com(1, 1), 0.02);
  EXPECT_EQ(model.pole_body.inertia_com(0, 0), 0.02);
  EXPECT_EQ(model.pole_body.inertia_com(2, 2), 0.00001);
  EXPECT_DOUBLE_EQ(geometry_from_model(model).pole_inertia_about_axis_at_com(), 0.02);
  ASSERT_EQ(changes.size(), 2u);
  EXPECT_EQ(changes[0].audit_line(), "link 'pole' inertia iyy 0.0166666667 -> 0.02 kg·m² (model_overrides)");
}

TEST(ModelOverrides, OffDiagonalEntriesStaySymmetric) {
  ModelDescription model = paper_model();
  LinkOverride pole = link_override("pole");
  pole.inertia = {{"ixz", 1e-6, pole.where + ".inertia.ixz"}};
  apply_model_overrides(model, overrides_of({pole}));
  EXPECT_EQ(model.pole().inertial->inertia_com(0, 2), 1e-6);
  EXPECT_EQ(model.pole().inertial->inertia_com(2, 0), 1e-6);
}

TEST(ModelOverrides, JointDampingAndFriction) {
  ModelDescription model = paper_model();
  JointOverride slide = joint_override("cart_slide");
  slide.friction = 0.2;
  JointOverride hinge = joint_override("pole_hinge");
  hinge.damping = 0.01;
  const auto changes = apply_model_overrides(model, overrides_of({}, {slide, hinge}));
  EXPECT_EQ(model.cart_joint_description().friction, 0.2);
  EXPECT_EQ(model.pole_joint_description().damping, 0.01);
  ASSERT_EQ(changes.size(), 2u);
  EXPECT_EQ(changes[0].audit_line(), "joint 'cart_slide' friction 0 -> 0.2 N (model_overrides)");
  EXPECT_EQ(changes[1].audit_line(), "joint 'pole_hinge' damping 0 -> 0.01 N·m·s/rad (model_overrides)");
}

TEST(ModelOverrides, CartMassOnACartCarryingAPoleInertia) {
  ModelDescription model = paper_model();
  LinkOverride cart = link_override("cart");
  cart.mass = 0.0;  // a massless cart stays regular: the pole has an inertia
  apply_model_overrides(model, overrides_of({cart}));
  EXPECT_EQ(model.cart_body.mass, 0.0);
}

TEST(ModelOverrides, UnknownLinkListsTheNamesWithADidYouMean) {
  LinkOverride o = link_override("polee");
  o.mass = 0.3;
  const std::string e = error_of(overrides_of({o}));
  EXPECT_THAT(e, HasSubstr("s.yaml:3: model_overrides.links.polee: no link 'polee' in "));
  EXPECT_THAT(e, HasSubstr("cartpole.urdf (did you mean 'pole'?); its links: rail, cart, pole"));
}

TEST(ModelOverrides, UnknownJointListsTheNamesWithADidYouMean) {
  JointOverride o = joint_override("cart_slider");
  o.friction = 0.1;
  const std::string e = error_of(overrides_of({}, {o}));
  EXPECT_THAT(e, HasSubstr("s.yaml:7: model_overrides.joints.cart_slider: no joint 'cart_slider'"));
  EXPECT_THAT(e, HasSubstr("(did you mean 'cart_slide'?); its joints: cart_slide, pole_hinge"));
}

TEST(ModelOverrides, NegativeOrNonFiniteMassIsRefusedAtItsLine) {
  LinkOverride o = link_override("pole");
  o.mass = -0.1;
  EXPECT_THAT(error_of(overrides_of({o})),
              HasSubstr("s.yaml:3: model_overrides.links.pole.mass: link 'pole': mass must be a finite number >= 0 [kg] (got -0.1)"));
  o.mass = std::nan("");
  EXPECT_THAT(error_of(overrides_of({o})), HasSubstr("mass must be a finite number >= 0 [kg] (got nan)"));
}

TEST(ModelOverrides, InertiaNotPositiveSemiDefinite) {
  LinkOverride o = link_override("pole");
  o.inertia = {{"iyy", -0.01, o.where + ".inertia.iyy"}};
  EXPECT_THAT(error_of(overrides_of({o})),
              HasSubstr("s.yaml:3: model_overrides.links.pole.inertia.iyy: link 'pole': inertia must be symmetric "
                        "positive semi-definite"));
}

TEST(ModelOverrides, InertiaBreakingTheTriangleInequality) {
  LinkOverride o = link_override("pole");
  o.inertia = {{"izz", 0.1, o.where + ".inertia.izz"}};  // 0.0167 + 0.0167 < 0.1
  EXPECT_THAT(error_of(overrides_of({o})), HasSubstr("model_overrides.links.pole.inertia.izz: link 'pole': principal "
                                                     "moments must satisfy the triangle inequality I1 + I2 >= I3"));
}

TEST(ModelOverrides, UnknownInertiaEntry) {
  LinkOverride o = link_override("pole");
  o.inertia = {{"iyx", 0.1, o.where + ".inertia.iyx"}};
  EXPECT_THAT(error_of(overrides_of({o})), HasSubstr("inertia.iyx: unknown inertia entry (did you mean"));
}

TEST(ModelOverrides, NegativeOrNonFiniteDampingAndFriction) {
  JointOverride o = joint_override("cart_slide");
  o.damping = -1.0;
  EXPECT_THAT(error_of(overrides_of({}, {o})),
              HasSubstr("s.yaml:7: model_overrides.joints.cart_slide.damping: joint 'cart_slide': damping must be a "
                        "finite number >= 0 [N·s/m] (got -1)"));
  o.damping.reset();
  o.friction = INFINITY;
  EXPECT_THAT(error_of(overrides_of({}, {o})),
              HasSubstr("model_overrides.joints.cart_slide.friction: joint 'cart_slide': friction must be a finite "
                        "number >= 0 [N] (got inf)"));
}

TEST(ModelOverrides, BaseLinksAreRefused) {
  LinkOverride o = link_override("rail");
  o.mass = 1.0;
  EXPECT_THAT(error_of(overrides_of({o})), HasSubstr("link 'rail' is part of the fixed base"));
}

TEST(ModelOverrides, ComOnThePoleAxisIsRefusedAsComingFromTheOverrides) {
  LinkOverride o = link_override("pole");
  o.com = Eigen::Vector3d(0, 0.3, 0);  // on the hinge axis (+y through the pivot)
  const std::string e = error_of(overrides_of({o}));
  EXPECT_THAT(e, HasSubstr("s.yaml:2: model_overrides: after model_overrides: "));
  EXPECT_THAT(e, HasSubstr("the pole's centre of mass lies on the pole axis"));
}

TEST(ModelOverrides, MasslessPoleIsRefusedAsComingFromTheOverrides) {
  LinkOverride o = link_override("pole");
  o.mass = 0.0;
  const std::string e = error_of(overrides_of({o}));
  EXPECT_THAT(e, HasSubstr("after model_overrides: "));
  EXPECT_THAT(e, HasSubstr("has no mass"));
}

TEST(ModelOverrides, MasslessCartWithPointMassPoleIsSingular) {
  LinkOverride cart = link_override("cart");
  cart.mass = 0.0;
  LinkOverride pole = link_override("pole");
  pole.inertia = {{"ixx", 0, ""}, {"iyy", 0, ""}, {"izz", 0, ""}};
  EXPECT_THAT(error_of(overrides_of({cart, pole})), HasSubstr("after model_overrides: "));
  EXPECT_THAT(error_of(overrides_of({cart, pole})), HasSubstr("mass matrix is singular"));
}

TEST(ModelOverrides, MasslessLinkNeedsAMassBeforeACom) {
  ModelDescription model = load_model("tests/data/urdf/accepted/massless_tip_and_sensor_links.urdf");
  int massless = -1;
  for (size_t i = 0; i < model.links.size(); ++i) {
    if (!model.links[i].inertial && model.body_of_link(static_cast<int>(i)) != model.base_link) {
      massless = static_cast<int>(i);
    }
  }
  ASSERT_GE(massless, 0);
  LinkOverride o = link_override(model.links[static_cast<size_t>(massless)].name);
  o.com = Eigen::Vector3d(0, 0, 0.1);
  EXPECT_THAT(error_of(overrides_of({o}), model), HasSubstr("has no <inertial>: give its mass too"));
  o.mass = 0.05;  // now a point mass welded to its body
  const double before = model.body_of_link(massless) == model.pole_link ? model.pole_body.mass : model.cart_body.mass;
  apply_model_overrides(model, overrides_of({o}));
  const double after = model.body_of_link(massless) == model.pole_link ? model.pole_body.mass : model.cart_body.mass;
  EXPECT_DOUBLE_EQ(after, before + 0.05);
}

TEST(ModelOverrides, FixedJointsHaveNoDynamics) {
  ModelDescription model = load_model("tests/data/urdf/accepted/tip_mass_welded_to_pole.urdf");
  std::string fixed;
  for (const Joint& j : model.joints) {
    if (j.type == JointType::fixed) fixed = j.name;
  }
  ASSERT_FALSE(fixed.empty());
  JointOverride o = joint_override(fixed);
  o.damping = 0.1;
  EXPECT_THAT(error_of(overrides_of({}, {o}), model), HasSubstr("is fixed: it has no motion"));
}

TEST(ModelOverrides, NoneLeaveTheModelAlone) {
  ModelDescription model = paper_model();
  EXPECT_TRUE(apply_model_overrides(model, ModelOverrides{}).empty());
  EXPECT_EQ(model.pole_body.mass, 0.2);
}

}  // namespace
}  // namespace cartpole
