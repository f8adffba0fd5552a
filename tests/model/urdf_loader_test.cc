#include "cartpole/model/urdf_loader.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "cartpole/core/error.h"
#include "src/model/cart_pole_geometry.h"

namespace cartpole {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

std::string load_error(const std::string& path, const ModelLoadOptions& options = {}) {
  try {
    load_model(path, options);
  } catch (const Error& e) {
    return e.what();
  }
  ADD_FAILURE() << path << " loaded without an error";
  return "";
}

// 1-based number of the first line containing `needle` (after the first line containing
// `after`, if given), so the expected line numbers come from the fixture text itself.
int line_containing(const std::string& path, const std::string& needle,
                    const std::string& after = "") {
  std::ifstream in(path);
  std::string line;
  bool armed = after.empty();
  for (int number = 1; std::getline(in, line); ++number) {
    if (!armed) {
      armed = line.find(after) != std::string::npos;
      continue;
    }
    if (line.find(needle) != std::string::npos) return number;
  }
  ADD_FAILURE() << "'" << needle << "' not found in " << path;
  return -1;
}

void expect_matrix_near(const Eigen::Matrix3d& actual, const Eigen::Matrix3d& expected,
                        double tolerance) {
  EXPECT_LE((actual - expected).cwiseAbs().maxCoeff(), tolerance)
      << "actual:\n" << actual << "\nexpected:\n" << expected;
}

void expect_vector_near(const Eigen::Vector3d& actual, const Eigen::Vector3d& expected,
                        double tolerance) {
  EXPECT_LE((actual - expected).cwiseAbs().maxCoeff(), tolerance)
      << "actual " << actual.transpose() << ", expected " << expected.transpose();
}

TEST(UrdfLoader, PaperModelHasTable1MassesComsAndInertias) {
  const std::string path = "models/cartpole.urdf";
  const ModelDescription model = load_model(path);
  EXPECT_EQ(model.source_path, path);
  EXPECT_EQ(model.name, "cartpole");
  ASSERT_EQ(model.links.size(), 3u);
  ASSERT_EQ(model.joints.size(), 2u);
  EXPECT_EQ(model.base().name, "rail");
  EXPECT_FALSE(model.base().inertial.has_value());
  EXPECT_EQ(model.cart().name, "cart");
  EXPECT_EQ(model.pole().name, "pole");
  EXPECT_EQ(model.cart().source_line, line_containing(path, "<link name=\"cart\">"));

  ASSERT_TRUE(model.cart().inertial.has_value());
  EXPECT_DOUBLE_EQ(model.cart().inertial->mass, 0.5);
  expect_vector_near(model.cart().inertial->com, {0, 0, -0.05}, 1e-15);

  ASSERT_TRUE(model.pole().inertial.has_value());
  const Inertial& pole = *model.pole().inertial;
  EXPECT_DOUBLE_EQ(pole.mass, 0.2);
  expect_vector_near(pole.com, {0, 0, 0.5}, 1e-15);
  const double across = 0.2 * 1.0 * 1.0 / 12.0;           // m(2l)^2/12
  const double along = 0.2 * 0.01 * 0.01 / 2.0;           // thin cylinder m r^2/2
  expect_matrix_near(pole.inertia_com, Eigen::Vector3d(across, across, along).asDiagonal(), 1e-15);

  const Joint& cart_joint = model.cart_joint_description();
  EXPECT_EQ(cart_joint.name, "cart_slide");
  EXPECT_EQ(cart_joint.type, JointType::prismatic);
  expect_vector_near(cart_joint.axis, Eigen::Vector3d::UnitX(), 0.0);
  ASSERT_TRUE(cart_joint.limits.has_value());
  EXPECT_DOUBLE_EQ(cart_joint.limits->lower, -1e6);
  EXPECT_DOUBLE_EQ(cart_joint.limits->upper, 1e6);
  EXPECT_EQ(cart_joint.damping, 0.0);
  EXPECT_EQ(cart_joint.friction, 0.0);

  const Joint& pole_joint = model.pole_joint_description();
  EXPECT_EQ(pole_joint.name, "pole_hinge");
  EXPECT_EQ(pole_joint.type, JointType::continuous);
  EXPECT_EQ(model.links[static_cast<size_t>(pole_joint.parent)].name, "cart");
  expect_vector_near(pole_joint.axis, Eigen::Vector3d::UnitY(), 0.0);
  EXPECT_FALSE(pole_joint.limits.has_value());  // continuous: no position limits
}

TEST(UrdfLoader, PaperModelVisualsHaveDistinctNamedColours) {
  const ModelDescription model = load_model("models/cartpole.urdf");
  std::vector<Material> materials;
  for (const Link& link : model.links) {
    ASSERT_EQ(link.visuals.size(), 1u) << link.name;
    materials.push_back(link.visuals.front().material);
    EXPECT_FALSE(materials.back().name.empty()) << link.name;
  }
  EXPECT_EQ(model.base().visuals.front().geometry.type, Geometry::Type::box);
  EXPECT_EQ(model.cart().visuals.front().geometry.type, Geometry::Type::box);
  expect_vector_near(model.cart().visuals.front().geometry.box_size, {0.3, 0.2, 0.1}, 0.0);
  const Geometry& rod = model.pole().visuals.front().geometry;
  EXPECT_EQ(rod.type, Geometry::Type::cylinder);
  EXPECT_DOUBLE_EQ(rod.length, 1.0);
  EXPECT_DOUBLE_EQ(rod.radius, 0.01);
  for (size_t a = 0; a < materials.size(); ++a) {
    for (size_t b = a + 1; b < materials.size(); ++b) {
      EXPECT_GT((materials[a].rgba - materials[b].rgba).norm(), 0.1)
          << materials[a].name << " vs " << materials[b].name;
    }
  }
}

TEST(UrdfLoader, TrackModelIsThePaperPlantWithTwoMetreLimits) {
  const ModelDescription track = load_model("models/cartpole_track_2m.urdf");
  const ModelDescription paper = load_model("models/cartpole.urdf");
  ASSERT_TRUE(track.cart_joint_description().limits.has_value());
  EXPECT_DOUBLE_EQ(track.cart_joint_description().limits->lower, -2.0);
  EXPECT_DOUBLE_EQ(track.cart_joint_description().limits->upper, 2.0);
  EXPECT_EQ(track.cart().inertial->mass, paper.cart().inertial->mass);
  EXPECT_EQ(track.pole().inertial->mass, paper.pole().inertial->mass);
  EXPECT_EQ(track.pole().inertial->inertia_com, paper.pole().inertial->inertia_com);
}

TEST(UrdfLoader, PaperModelGeometryEqualsTable1) {
  const CartPoleGeometry g = geometry_from_model(load_model("models/cartpole.urdf"));
  const CartPoleGeometry table1 = CartPoleGeometry::paper_table1();
  expect_vector_near(g.e_W, table1.e_W, 1e-15);
  expect_vector_near(g.a_W, table1.a_W, 1e-15);
  EXPECT_DOUBLE_EQ(g.cart_mass, table1.cart_mass);
  EXPECT_DOUBLE_EQ(g.pole_mass, table1.pole_mass);
  EXPECT_NEAR(g.com_distance_from_axis(), table1.com_distance_from_axis(), 1e-15);
  EXPECT_NEAR(g.pole_inertia_about_axis_at_com(), table1.pole_inertia_about_axis_at_com(), 1e-15);
  expect_vector_near(g.p_W_pivot0, table1.p_W_pivot0, 1e-15);
}

// The variant's pole inertia, by hand: written for a bar along the inertial x axis, diag(a, b, c)
// with a = m(w^2+t^2)/12, b = m(L^2+t^2)/12, c = m(L^2+w^2)/12; rpy = (phi, -pi/2, 0) gives
// R = Ry(-pi/2) Rx(phi). Rx(phi) mixes y and z: yy = b cos^2 + c sin^2, zz = b sin^2 + c cos^2,
// yz = (b - c) sin cos. Ry(-pi/2) then sends inertial x to link z, y to y, z to -x, so
// I_L = [[zz, -yz, 0], [-yz, yy, 0], [0, 0, a]].
Eigen::Matrix3d variant_pole_inertia_by_hand() {
  const double m = 0.35, L = 0.8, w = 0.04, t = 0.02, phi = 0.3;
  const double a = m * (w * w + t * t) / 12, b = m * (L * L + t * t) / 12,
               c = m * (L * L + w * w) / 12;
  const double s = std::sin(phi), co = std::cos(phi);
  const double yy = b * co * co + c * s * s, zz = b * s * s + c * co * co, yz = (b - c) * s * co;
  Eigen::Matrix3d I;
  I << zz, -yz, 0, -yz, yy, 0, 0, 0, a;
  return I;
}

TEST(UrdfLoader, VariantRotatesInertiaNormalizesAxesAndKeepsOffsets) {
  const ModelDescription model = load_model("models/cartpole_variant.urdf");
  EXPECT_EQ(model.name, "cartpole_variant");
  EXPECT_EQ(model.base().name, "ground");
  EXPECT_EQ(model.cart().name, "trolley");
  EXPECT_EQ(model.pole().name, "pendulum");
  const int track = model.find_link("track");
  ASSERT_GE(track, 0);
  ASSERT_TRUE(model.links[static_cast<size_t>(track)].inertial.has_value());  // base with mass
  EXPECT_DOUBLE_EQ(model.links[static_cast<size_t>(track)].inertial->mass, 4.0);

  EXPECT_DOUBLE_EQ(model.cart().inertial->mass, 1.3);
  expect_vector_near(model.cart().inertial->com, {0.01, 0, -0.04}, 1e-15);
  const Inertial& pole = *model.pole().inertial;
  EXPECT_DOUBLE_EQ(pole.mass, 0.35);
  expect_vector_near(pole.com, {0, 0, 0.4}, 1e-15);
  expect_matrix_near(pole.inertia_com, variant_pole_inertia_by_hand(), 1e-12);
  EXPECT_GT(std::abs(pole.inertia_com(0, 1)), 1e-6);  // the rotation really mixes axes

  const Joint& slide = model.cart_joint_description();
  EXPECT_EQ(slide.name, "trolley_slide");
  expect_vector_near(slide.axis, {0, -1, 0}, 1e-15);
  expect_vector_near(slide.axis_in_file, {0, -3, 0}, 0.0);
  const Joint& hinge = model.pole_joint_description();
  EXPECT_EQ(hinge.name, "pendulum_hinge");
  EXPECT_EQ(hinge.type, JointType::revolute);
  expect_vector_near(hinge.axis, {0, -1, 0}, 1e-15);
  expect_vector_near(hinge.axis_in_file, {0, -2, 0}, 0.0);
  expect_vector_near(hinge.origin.translation, {0.03, -0.02, 0.06}, 1e-15);
  Eigen::Matrix3d yaw_90;  // Rz(+90 deg)
  yaw_90 << 0, -1, 0, 1, 0, 0, 0, 0, 1;
  expect_matrix_near(hinge.origin.rotation, yaw_90, 1e-15);
  ASSERT_TRUE(hinge.limits.has_value());
  EXPECT_DOUBLE_EQ(hinge.limits->lower, -1.5);
  EXPECT_DOUBLE_EQ(hinge.limits->upper, 1.5);
}

TEST(UrdfLoader, VariantGeometryInWorldKeepsThePaperSignConvention) {
  const CartPoleGeometry g = geometry_from_model(load_model("models/cartpole_variant.urdf"));
  EXPECT_DOUBLE_EQ(g.cart_mass, 1.3);
  EXPECT_DOUBLE_EQ(g.pole_mass, 0.35);
  expect_vector_near(g.e_W, Eigen::Vector3d::UnitX(), 1e-15);
  expect_vector_near(g.a_W, Eigen::Vector3d::UnitY(), 1e-15);
  // Track at (0.2, -0.1, 0.3) yawed 90 deg; pivot offset (0.03, -0.02, 0.06) in that frame.
  expect_vector_near(g.p_W_pivot0, {0.2 + 0.02, -0.1 + 0.03, 0.3 + 0.06}, 1e-15);
  EXPECT_NEAR(g.com_distance_from_axis(), 0.4, 1e-15);
  // The pole axis is the pole frame's -y, so the axis inertia is the hand computation's yy.
  EXPECT_NEAR(g.pole_inertia_about_axis_at_com(), variant_pole_inertia_by_hand()(1, 1), 1e-15);
  EXPECT_GT(g.r_W_com(0.1).x(), 0.0);  // +theta leans toward +x
  EXPECT_NEAR(g.r_W_com(0.0).z(), 0.4, 1e-15);
}

TEST(UrdfLoader, JointsCanBeNamed) {
  const ModelDescription model =
      load_model("models/cartpole.urdf", {.cart_joint_name = "cart_slide",
                                          .pole_joint_name = "pole_hinge"});
  EXPECT_EQ(model.cart_joint_description().name, "cart_slide");
  EXPECT_EQ(model.pole_joint_description().name, "pole_hinge");
}

TEST(UrdfLoader, WrongJointNameListsTheJointsThatExist) {
  const std::string message =
      load_error("models/cartpole.urdf", {.cart_joint_name = "rail_slide", .pole_joint_name = ""});
  EXPECT_THAT(message, StartsWith("models/cartpole.urdf: "));
  EXPECT_THAT(message, HasSubstr("no joint named 'rail_slide' for the cart joint"));
  EXPECT_THAT(message, HasSubstr("cart_slide (prismatic), pole_hinge (continuous)"));
}

TEST(UrdfLoader, NamedJointOfTheWrongTypeIsRefused) {
  const std::string path = "models/cartpole.urdf";
  const std::string message = load_error(path, {.cart_joint_name = "", .pole_joint_name = "cart_slide"});
  EXPECT_THAT(message, StartsWith(path + ":" +
                                  std::to_string(line_containing(path, "<joint name=\"cart_slide\"")) +
                                  ": joint 'cart_slide': "));
  EXPECT_THAT(message, HasSubstr("named as the pole joint but is prismatic (expected revolute/continuous)"));
}

TEST(UrdfLoader, NamingOneOfTwoPrismaticJointsRefusesTheOther) {
  const std::string path = "tests/data/urdf/two_prismatic_joints.urdf";
  const std::string message = load_error(path, {.cart_joint_name = "slide", .pole_joint_name = ""});
  EXPECT_THAT(message, StartsWith(path + ":" +
                                  std::to_string(line_containing(path, "<joint name=\"second_slide\"")) +
                                  ": joint 'second_slide': "));
  EXPECT_THAT(message, HasSubstr("extra moving joint (prismatic) is not supported"));
}

TEST(UrdfLoader, MissingFileIsAnError) {
  EXPECT_EQ(load_error("tests/data/urdf/does_not_exist.urdf"),
            "tests/data/urdf/does_not_exist.urdf: cannot open URDF file: no such file");
}

TEST(UrdfLoader, DirectoryIsAnError) {
  EXPECT_EQ(load_error("tests/data/urdf"), "tests/data/urdf: cannot open URDF file: it is a directory");
}

TEST(UrdfLoader, DeviceIsAnErrorNotAnEndlessRead) {
  EXPECT_EQ(load_error("/dev/zero"), "/dev/zero: cannot open URDF file: not a regular file (a device, FIFO or socket)");
}

TEST(UrdfLoader, MinimalValidFixtureLoads) {
  // Every defect fixture is this file with one change, so each error comes from its defect.
  const ModelDescription model = load_model("tests/data/urdf/minimal_valid.urdf");
  EXPECT_EQ(model.cart_joint_description().name, "slide");
  EXPECT_EQ(model.pole_joint_description().name, "hinge");
}

TEST(UrdfLoader, DuplicateLinkNamesTheFirstDefinition) {
  const std::string path = "tests/data/urdf/duplicate_link.urdf";
  EXPECT_THAT(load_error(path),
              HasSubstr("defined twice (first at line " +
                        std::to_string(line_containing(path, "<link name=\"cart\">")) + ")"));
}

struct FixtureCase {
  std::string name;         // tests/data/urdf/<name>.urdf
  std::string line_needle;  // text on the line the message must cite; "" = no line expected
  std::string needle_after; // look for line_needle only after the line containing this
  std::vector<std::string> fragments;  // element, expected, found
};
// Names the case in test output (instead of a byte dump).
void PrintTo(const FixtureCase& c, std::ostream* os) { *os << c.name; }

class UrdfFixture : public ::testing::TestWithParam<FixtureCase> {};

TEST_P(UrdfFixture, GivesItsExpectedMessage) {
  const FixtureCase& c = GetParam();
  const std::string path = "tests/data/urdf/" + c.name + ".urdf";
  const std::string message = load_error(path);
  if (c.line_needle.empty()) {
    EXPECT_THAT(message, StartsWith(path + ": "));
  } else {
    const int line = line_containing(path, c.line_needle, c.needle_after);
    EXPECT_THAT(message, StartsWith(path + ":" + std::to_string(line) + ": "));
  }
  for (const std::string& fragment : c.fragments) EXPECT_THAT(message, HasSubstr(fragment));
}

const FixtureCase kFixtureCases[] = {
    {"missing_inertial", "<link name=\"pole\">", "",
     {"link 'pole': ", "a moving link needs an <inertial>", "found no <inertial>"}},
    {"negative_mass", "<mass value=\"-0.2\"/>", "",
     {"link 'pole': ", "mass must be positive", "got -0.2 kg"}},
    {"nan_mass", "<mass value=\"nan\"/>", "",
     {"link 'pole': ", "<inertial/mass value> must be a finite number", "got 'nan'"}},
    {"non_numeric_mass", "<mass value=\"abc\"/>", "",
     {"link 'pole': ", "must be a finite number", "got 'abc'", "[urdfdom: Inertial: mass [abc]"}},
    {"inertia_not_positive_definite", "ixy=\"0.03\"", "",
     {"link 'pole': ", "inertia must be symmetric positive semi-definite", "principal moments -0.0133"}},
    {"inertia_triangle_inequality", "izz=\"0.01\"", "",
     {"link 'pole': ", "triangle inequality", "principal moments 0.001 0.001 0.01"}},
    {"zero_axis", "<axis xyz=\"0 0 0\"/>", "",
     {"joint 'hinge': axis must be non-zero (got 0 0 0)"}},
    {"short_axis", "<axis xyz=\"0 1\"/>", "",
     {"joint 'hinge': ", "<axis xyz> must be 3 finite numbers", "got '0 1'"}},
    {"prismatic_without_limits", "<joint name=\"slide\"", "",
     {"joint 'slide': ", "a prismatic joint needs <limit", "found no <limit>", "urdfdom: "}},
    {"limit_lower_above_upper", "<limit lower=\"2\"", "",
     {"joint 'slide': ", "lower must be below upper", "lower=2 m, upper=-2 m"}},
    {"missing_child_link", "<child link=\"carriage\"/>", "",
     {"joint 'slide': ", "child link 'carriage' is not defined", "links: base, cart, pole"}},
    {"missing_parent_link", "<parent link=\"rail\"/>", "",
     {"joint 'slide': ", "parent link 'rail' is not defined", "links: base, cart, pole"}},
    {"malformed", "<mass value=\"0.5\">", "", {"malformed XML", "MISMATCHED_ELEMENT"}},
    {"empty", "", "", {"malformed XML", "EMPTY_DOCUMENT"}},
    {"link_name_not_utf8", "", "", {"URDF file is not UTF-8 text: line 4, column 19 (byte 0xFF)"}},
    {"wrong_root_element", "<sdf", "", {"expected the root element <robot>, found <sdf>"}},
    {"xacro_not_expanded", "<xacro:property", "",
     {"this is a xacro file (element <xacro:property>)", "expand it first, e.g. `xacro xacro_not_expanded.urdf > robot.urdf`"}},
    {"unsupported_joint_type", "type=\"floating\"", "",
     {"joint 'slide': ", "joint type 'floating' is not supported",
      "expected fixed, prismatic, revolute or continuous"}},
    {"unknown_joint_type", "type=\"ball\"", "",
     {"joint 'hinge': ", "unknown joint type 'ball'",
      "expected fixed, prismatic, revolute or continuous"}},
    {"no_prismatic_joint", "", "",
     {"no prismatic joint found for the cart", "slide (fixed), hinge (continuous)"}},
    {"no_revolute_joint", "", "",
     {"no revolute/continuous joint found for the pole", "slide (prismatic), hinge (fixed)"}},
    {"two_prismatic_joints", "", "",
     {"found 2 prismatic joints: slide, second_slide", "name one with cart_joint_name"}},
    {"negative_damping", "<dynamics", "",
     {"joint 'hinge': ", "<dynamics damping> must be a finite number >= 0 (N·m·s/rad and N·m)", "got -0.1"}},
    {"negative_friction", "<dynamics", "",
     {"joint 'hinge': ", "<dynamics friction> must be a finite number >= 0", "got -0.05"}},
    {"pole_not_on_cart", "<parent link=\"base\"/>", "<joint name=\"hinge\"",
     {"joint 'hinge': ", "parent must be the cart link 'cart'", "or a link welded to it", "found link 'base'"}},
    // Not physical, or not a cart-pole the cart can balance (derive_cart_pole).
    {"singular_mass_matrix", "<link name=\"cart\">", "",
     {"link 'cart': ", "the mass matrix is singular at θ = ", "a cart of mass 0 kg carrying a pole with no inertia"}},
    {"pole_axis_vertical", "<joint name=\"hinge\"", "",
     {"joint 'hinge': ", "the pole axis is vertical (0 0 1 in world)", "no joint angle is upright"}},
    {"com_on_pole_axis", "<joint name=\"hinge\"", "",
     {"joint 'hinge': ", "the pole's centre of mass lies on the pole axis (0 m from it)", "no joint angle is upright"}},
    {"pole_swings_across_travel", "<joint name=\"hinge\"", "",
     {"joint 'hinge': ", "the pole swings across the cart's travel (cart direction 1 0 0, pole axis 1 0 0",
      "a cart force cannot move the pole"}},
    {"limits_exclude_upright", "<joint name=\"hinge\"", "",
     {"joint 'hinge': ", "the joint's <limit> [-0.5, 0.5] rad excludes upright (joint angle 3.14159265 rad"}},
    {"duplicate_link", "<link name=\"cart\"/>", "", {"link 'cart': ", "defined twice"}},
    // Found by tests/fuzz/urdf_loader_fuzz (urdfdom said only "Two root links found").
    {"joint_child_is_its_parent", "<child link=\"cart\"/>", "<joint name=\"hinge\"",
     {"joint 'hinge': ", "child link 'cart' is also its parent", "a joint connects two different links"}},
};

INSTANTIATE_TEST_SUITE_P(BadUrdf, UrdfFixture, ::testing::ValuesIn(kFixtureCases),
                         [](const ::testing::TestParamInfo<FixtureCase>& param_info) {
                           return param_info.param.name;
                         });

TEST(UrdfLoader, EveryFixtureFileHasACase) {
  // A fixture added without a case would be dead weight; one listed without a file fails above.
  size_t files = 0;
  for (const auto& entry : std::filesystem::directory_iterator("tests/data/urdf")) {
    if (entry.path().extension() == ".urdf") ++files;
  }
  // minimal_valid.urdf is loaded by MinimalValidFixtureLoads, mesh_visuals.urdf by the mesh tests
  // (tests/model/mesh_uri_test.cc, tests/render/); physical variants live in accepted/.
  EXPECT_EQ(files, std::size(kFixtureCases) + 2);
}

}  // namespace
}  // namespace cartpole
