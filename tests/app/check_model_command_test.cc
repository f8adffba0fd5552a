#include "src/app/check_model_command.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "cartpole/model/urdf_loader.h"

namespace cartpole {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;
using ::testing::StartsWith;

std::string audit_of(const std::string& path) {
  std::ostringstream out;
  ParameterList settings({{"integrator", "rk4", "test"}});
  const auto bullet = engine_registry().get("bullet", "test").configure(settings);
  print_model_audit(load_model(path), out, *bullet, PlantSettings{});
  return out.str();
}

TEST(CheckModelAudit, PaperModelReportsMassesRolesAndSigns) {
  const std::string audit = audit_of("models/cartpole.urdf");
  EXPECT_THAT(audit, HasSubstr("File:  models/cartpole.urdf"));
  EXPECT_THAT(audit, HasSubstr("Robot: cartpole"));
  EXPECT_THAT(audit, HasSubstr("rail  [fixed base (root)]  massless"));
  EXPECT_THAT(audit, HasSubstr("mass       0.2 kg"));
  EXPECT_THAT(audit, HasSubstr("COM        0 0 0.5 m"));
  EXPECT_THAT(audit, HasSubstr("principal moments 1e-05 0.0166666667 0.0166666667 kg·m²"));
  EXPECT_THAT(audit, HasSubstr("cart_slide  prismatic  rail -> cart  [cart joint]"));
  EXPECT_THAT(audit, HasSubstr("pole_hinge  continuous  cart -> pole  [pole joint]"));
  EXPECT_THAT(audit, HasSubstr("limits     -1000000 .. 1000000 m"));
  EXPECT_THAT(audit, HasSubstr("theta  the pole angle from upright, rad: pole joint angle q = 0 + theta"));
  EXPECT_THAT(audit, HasSubstr("+F pushes the cart along           +e_W = 1 0 0"));
  EXPECT_THAT(audit, HasSubstr("+theta leans the pole toward       +e_W (d(COM . e_W)/d(theta) = 0.5 m/rad"));
  EXPECT_THAT(audit, HasSubstr("cart joint 'cart_slide'  damping 0 N·s/m, Coulomb friction 0 N"));
  EXPECT_THAT(audit, HasSubstr("Actuator: the cart joint's <limit effort> 1000000 N is the default force limit"));
  EXPECT_THAT(audit, ::testing::Not(HasSubstr("normalized from")));
}

TEST(CheckModelAudit, ReportsTheBulletLinksAndEveryOverriddenEngineDefault) {
  const std::string audit = audit_of("models/cartpole.urdf");
  EXPECT_THAT(audit, HasSubstr("link 1 (pole): mass 0.2 kg, principal inertia 1e-05 0.0166666667 0.0166666667"));
  EXPECT_THAT(audit, HasSubstr("track: unbounded"));
  EXPECT_THAT(audit, HasSubstr("multibody.linear_damping: 0.04 -> 0"));
  EXPECT_THAT(audit, HasSubstr("multibody.max_coordinate_velocity: 100 -> 10000"));
  EXPECT_THAT(audit, HasSubstr("world.substeps_per_step"));
  EXPECT_THAT(audit_of("models/cartpole_track_2m.urdf"),
              HasSubstr("track limits enforced by a joint-limit constraint: -2 .. 2 m"));
}

TEST(CheckModelAudit, VariantReportsNormalizedAxesAndRotatedOrigins) {
  const std::string audit = audit_of("models/cartpole_variant.urdf");
  EXPECT_THAT(audit, HasSubstr("axis       0 -1 0  (normalized from 0 -3 0)"));
  EXPECT_THAT(audit, HasSubstr("axis       0 -1 0  (normalized from 0 -2 0)"));
  EXPECT_THAT(audit, HasSubstr("origin     xyz 0.03 -0.02 0.06 m, rpy 0 0 1.57079633 rad"));
  EXPECT_THAT(audit, HasSubstr("track  [fixed base (fixed to the root)]"));
  EXPECT_THAT(audit, HasSubstr("pivot at x = 0                    0.22 -0.07 0.36 m"));
  EXPECT_THAT(audit, HasSubstr("limits     -1.5 .. 1.5 rad"));
  EXPECT_THAT(audit, HasSubstr("+theta leans the pole toward       +e_W (d(COM . e_W)/d(theta) = 0.4 m/rad"));
}

TEST(CheckModelAudit, SignsAreAgainstTheCartsOwnDirectionAndUprightIsComputed) {
  // A cart along +y with a pole about +x: +q leans toward -y, so theta = -q.
  const std::string along_y = audit_of("tests/data/urdf/accepted/cart_along_y_pole_about_x.urdf");
  EXPECT_THAT(along_y, HasSubstr("pole joint angle q = 0 - theta"));
  EXPECT_THAT(along_y, HasSubstr("+F pushes the cart along           +e_W = 0 1 0"));
  EXPECT_THAT(along_y, HasSubstr("(d(COM . e_W)/d(theta) = 0.5 m/rad at upright)"));
  const std::string hanging = audit_of("tests/data/urdf/accepted/hanging_at_joint_zero.urdf");
  EXPECT_THAT(hanging, HasSubstr("upright at pole joint angle        3.14159265 rad"));
  const std::string damped = audit_of("tests/data/urdf/accepted/joint_damping_friction.urdf");
  EXPECT_THAT(damped, HasSubstr("cart joint 'slide'  damping 0.5 N·s/m, Coulomb friction 0.2 N"));
  EXPECT_THAT(damped, HasSubstr("pole joint 'hinge'  damping 0.002 N·m·s/rad, Coulomb friction 0.001 N·m"));
}

struct CommandResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// Runs the real binary (from the repository top, as ctest does) and collects its streams.
CommandResult run_cartpole(const std::string& arguments) {
  const std::string stem = ::testing::TempDir() + "check_model_" +
                           ::testing::UnitTest::GetInstance()->current_test_info()->name();
  const std::string command = std::string(CARTPOLE_BINARY) + " " + arguments + " >" + stem +
                              ".out 2>" + stem + ".err";
  const int status = std::system(command.c_str());
  CommandResult result;
  if (status != -1 && WIFEXITED(status)) result.exit_code = WEXITSTATUS(status);
  result.out = read_file(stem + ".out");
  result.err = read_file(stem + ".err");
  return result;
}

TEST(CheckModelCommand, GoodFileExitsZeroWithTheAudit) {
  const CommandResult r = run_cartpole("check-model models/cartpole.urdf");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, StartsWith("File:  models/cartpole.urdf\nRobot: cartpole\n"));
  EXPECT_EQ(r.err, "");
}

TEST(CheckModelCommand, BadFileExitsOneWithThePreciseError) {
  const CommandResult r = run_cartpole("check-model tests/data/urdf/zero_axis.urdf");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.out, "");
  // Line 27 of the fixture is its <axis xyz="0 0 0"/>; the loader test derives it from the text.
  EXPECT_THAT(r.err, StartsWith("error: tests/data/urdf/zero_axis.urdf:27: joint 'hinge': "
                                "axis must be non-zero (got 0 0 0)"));
}

TEST(CheckModelCommand, UrdfdomMessagesGoIntoTheErrorNotStderrNoise) {
  const CommandResult r = run_cartpole("check-model tests/data/urdf/non_numeric_mass.urdf");
  EXPECT_EQ(r.exit_code, 1);
  // One line: "error: ...", urdfdom's own words inside it, nothing printed by console_bridge.
  EXPECT_THAT(r.err, StartsWith("error: tests/data/urdf/non_numeric_mass.urdf:14: link 'pole': "));
  EXPECT_THAT(r.err, HasSubstr("[urdfdom: Inertial: mass [abc] is not a float"));
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

TEST(CheckModelCommand, MissingFileExitsOne) {
  const CommandResult r = run_cartpole("check-model models/no_such_model.urdf");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "error: models/no_such_model.urdf: cannot open URDF file: no such file\n");
}

TEST(CheckModelCommand, JointFlagsSelectAndRefuse) {
  const CommandResult named =
      run_cartpole("check-model models/cartpole.urdf --cart-joint cart_slide --pole-joint pole_hinge");
  EXPECT_EQ(named.exit_code, 0) << named.err;
  const CommandResult wrong = run_cartpole("check-model models/cartpole.urdf --pole-joint swing");
  EXPECT_EQ(wrong.exit_code, 1);
  EXPECT_THAT(wrong.err, HasSubstr("no joint named 'swing' for the pole joint (joints: "
                                   "cart_slide (prismatic), pole_hinge (continuous))"));
}

// Usage errors are bad input: in the tool's words, exit 1 as the README says (not CLI11's 100+ codes).
TEST(CheckModelCommand, UsageErrorsExitOneInTheToolsWords) {
  const CommandResult r = run_cartpole("check-model");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.err, HasSubstr("error: file: required, not given (cartpole check-model --help)"));
  const CommandResult range = run_cartpole("check-model models/cartpole.urdf --dt -1");
  EXPECT_EQ(range.exit_code, 1);
  const CommandResult unknown = run_cartpole("runn scenarios/paper_case1.yaml");
  EXPECT_EQ(unknown.exit_code, 1);
  const CommandResult help = run_cartpole("--help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_THAT(help.out, HasSubstr("check-model"));
}

// The engine section comes from the engine registry: any registered engine, its own settings
// checked, a misspelled name answered with the registered ones.
TEST(CheckModelCommand, AuditsTheChosenEngine) {
  const CommandResult analytic = run_cartpole("check-model models/cartpole.urdf --engine analytic");
  EXPECT_EQ(analytic.exit_code, 0) << analytic.err;
  EXPECT_THAT(analytic.out, HasSubstr("Closed-form plant: Lagrange's equations"));
  EXPECT_THAT(analytic.out, Not(HasSubstr("Engine defaults overridden")));
  const CommandResult semi = run_cartpole("check-model models/cartpole.urdf --integrator semi_implicit");
  EXPECT_THAT(semi.out, HasSubstr("plant dt 0.001 s, semi_implicit)"));
  const CommandResult misspelled = run_cartpole("check-model models/cartpole.urdf --engine bulet");
  EXPECT_EQ(misspelled.exit_code, 1);
  EXPECT_THAT(misspelled.err, HasSubstr("--engine: unknown plant engine 'bulet' (did you mean 'bullet'?); "
                                        "registered: bullet, analytic"));
  const CommandResult bad = run_cartpole("check-model models/cartpole.urdf --engine analytic --integrator semi_implicit");
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_THAT(bad.err, HasSubstr("--integrator: expected one of rk4, got 'semi_implicit'"));
}

}  // namespace
}  // namespace cartpole
