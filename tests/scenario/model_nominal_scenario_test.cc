// The scenario side of model_overrides and controller.nominal: reading (file:line errors, --set
// paths), the overridden model, the resolved nominal and what the resolved scenario says.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "controllers/baselines/lqr_controller.h"
#include "cartpole/core/error.h"
#include "src/scenario/scenario.h"

namespace cartpole {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

// A scenario file in a temporary directory: `model:` names the repository's paper model (absolute),
// the body follows from line 4 on.
std::string write_scenario(const std::string& name, const std::string& body) {
  const fs::path dir = fs::path(::testing::TempDir()) / "model_nominal_scenario_test";
  fs::create_directories(dir);
  const fs::path file = dir / (name + ".yaml");
  std::ofstream out(file);
  out << "model: " << fs::absolute("models/cartpole.urdf").string() << "\n"
      << "duration: 0.1\n"
      << "seed: 1\n"
      << body;
  return file.string();
}

std::string error_of(const std::string& file, const std::vector<std::string>& overrides = {}) {
  try {
    load_scenario(file, overrides);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

const std::string kLqr = "controller:\n  type: lqr\n";

const LqrConfig& lqr_config(const Scenario& s, std::unique_ptr<Controller>& holder) {
  holder = s.controller->make();
  return dynamic_cast<const LqrController&>(*holder).config();
}

TEST(ScenarioModelOverrides, HeavierPoleReachesTheModelAndTheLqrNominal) {
  const std::string file = write_scenario(
      "heavier_pole", "model_overrides: {links: {pole: {mass: 0.3, com: [0, 0, 0.6]}}, joints: {cart_slide: {friction: 0.2}}}\n" + kLqr);
  const Scenario s = load_scenario(file);
  EXPECT_EQ(s.model.pole_body.mass, 0.3);
  EXPECT_EQ(s.model.pole_body.com.z(), 0.6);
  EXPECT_EQ(s.model.cart_joint_description().friction, 0.2);
  const std::vector<std::string> audit = model_override_audit_lines(s.model_override_changes);
  ASSERT_EQ(audit.size(), 3u);
  EXPECT_EQ(audit[0], "link 'pole' mass 0.2 -> 0.3 kg (model_overrides)");
  EXPECT_EQ(audit[2], "joint 'cart_slide' friction 0 -> 0.2 N (model_overrides)");
  // The LQR nominal follows the overridden model by default.
  EXPECT_EQ(s.nominal.source, "model");
  EXPECT_EQ(s.nominal.nominal.pole_mass, 0.3);
  EXPECT_NEAR(s.nominal.nominal.pole_com_distance, 0.6, 1e-15);
  EXPECT_TRUE(s.nominal.matches_plant());
  std::unique_ptr<Controller> holder;
  EXPECT_EQ(lqr_config(s, holder).nominal.pole_mass, 0.3);
  // The resolved scenario lists the overrides and states the nominal.
  EXPECT_EQ(s.resolved["model_overrides"]["links"]["pole"]["mass"].Scalar(), "0.3");
  EXPECT_EQ(s.resolved["model_overrides"]["joints"]["cart_slide"]["friction"].Scalar(), "0.2");
  EXPECT_EQ(s.resolved["controller"]["nominal"]["source"].Scalar(), "model");
  EXPECT_EQ(s.resolved["controller"]["nominal"]["pole_mass"].Scalar(), "0.3");
}

TEST(ScenarioModelOverrides, SetOnTheCommandLine) {
  const std::string file = write_scenario("set_pole_mass", kLqr);
  const Scenario s = load_scenario(file, {"model_overrides.links.pole.mass=0.3"});
  EXPECT_EQ(s.model.pole_body.mass, 0.3);
  EXPECT_EQ(s.nominal.nominal.pole_mass, 0.3);
  EXPECT_THAT(error_of(file, {"model_overrides.links.pole.mass=-1"}),
              HasSubstr(": --set model_overrides.links.pole.mass: expected a non-negative number [kg], got '-1'"));
  EXPECT_THAT(error_of(file, {"model_overrides.links.polee.mass=0.3"}),
              HasSubstr("model_overrides.links.polee: no link 'polee' in "));
}

TEST(ScenarioModelOverrides, NoOverridesLeaveNoSection) {
  const Scenario s = load_scenario(write_scenario("none", kLqr));
  EXPECT_FALSE(s.resolved["model_overrides"].IsDefined());
  EXPECT_TRUE(s.model_override_changes.empty());
}

TEST(ScenarioModelOverrides, ErrorsNameTheScenarioLine) {
  EXPECT_THAT(error_of(write_scenario("unknown_link", "model_overrides:\n  links:\n    polee: {mass: 0.3}\n")),
              HasSubstr("unknown_link.yaml:6: model_overrides.links.polee: no link 'polee' in "));
  EXPECT_THAT(error_of(write_scenario("unknown_link", "model_overrides:\n  links:\n    polee: {mass: 0.3}\n")),
              HasSubstr("(did you mean 'pole'?); its links: rail, cart, pole"));
  EXPECT_THAT(error_of(write_scenario("unknown_joint", "model_overrides:\n  joints:\n    slider: {friction: 0.2}\n")),
              HasSubstr("unknown_joint.yaml:6: model_overrides.joints.slider: no joint 'slider'"));
  EXPECT_THAT(error_of(write_scenario("unknown_field", "model_overrides:\n  links:\n    pole:\n      mas: 0.3\n")),
              HasSubstr("unknown_field.yaml:7: model_overrides.links.pole.mas: unknown key (did you mean 'mass'?)"));
  EXPECT_THAT(error_of(write_scenario("unknown_section", "model_overrides:\n  link:\n    pole: {mass: 0.3}\n")),
              HasSubstr("unknown_section.yaml:5: model_overrides.link: unknown key (did you mean 'links'?)"));
  EXPECT_THAT(error_of(write_scenario("negative_mass", "model_overrides:\n  links:\n    pole:\n      mass: -0.2\n")),
              HasSubstr("negative_mass.yaml:7: model_overrides.links.pole.mass: expected a non-negative number [kg]"));
  EXPECT_THAT(error_of(write_scenario("infinite_mass", "model_overrides:\n  links:\n    pole:\n      mass: .inf\n")),
              HasSubstr("infinite_mass.yaml:7: model_overrides.links.pole.mass: expected a finite number [kg]"));
  EXPECT_THAT(error_of(write_scenario("bad_com", "model_overrides:\n  links:\n    pole:\n      com: [0, 0]\n")),
              HasSubstr("bad_com.yaml:7: model_overrides.links.pole.com: expected a list of 3 numbers [m], got 2 entries"));
  EXPECT_THAT(
      error_of(write_scenario("bad_inertia", "model_overrides:\n  links:\n    pole:\n      inertia: {izz: 0.5}\n")),
      HasSubstr("bad_inertia.yaml:7: model_overrides.links.pole.inertia.izz: link 'pole': principal moments must "
                "satisfy the triangle inequality"));
  EXPECT_THAT(
      error_of(write_scenario("negative_inertia", "model_overrides:\n  links:\n    pole:\n      inertia: {ixx: -1}\n")),
      HasSubstr("negative_inertia.yaml:7: model_overrides.links.pole.inertia.ixx: link 'pole': inertia must be "
                "symmetric positive semi-definite"));
  EXPECT_THAT(
      error_of(write_scenario("unknown_inertia", "model_overrides:\n  links:\n    pole:\n      inertia: {iyx: 1}\n")),
      HasSubstr("unknown_inertia.yaml:7: model_overrides.links.pole.inertia.iyx: unknown key (did you mean"));
  EXPECT_THAT(error_of(write_scenario("negative_damping",
                                      "model_overrides:\n  joints:\n    pole_hinge:\n      damping: -0.1\n")),
              HasSubstr("negative_damping.yaml:7: model_overrides.joints.pole_hinge.damping: expected a non-negative "
                        "number"));
  EXPECT_THAT(error_of(write_scenario("empty_link", "model_overrides:\n  links:\n    pole: {}\n")),
              HasSubstr("empty_link.yaml:6: model_overrides.links.pole: expected at least one of mass, com, inertia"));
  EXPECT_THAT(error_of(write_scenario("empty_section", "model_overrides: {}\n")),
              HasSubstr("empty_section.yaml:4: model_overrides: expected links and/or joints to override"));
  EXPECT_THAT(error_of(write_scenario("base_link", "model_overrides: {links: {rail: {mass: 1}}}\n")),
              HasSubstr("model_overrides.links.rail: link 'rail' is part of the fixed base"));
}

TEST(ScenarioModelOverrides, ComOnThePoleAxisIsRefusedAsComingFromTheOverrides) {
  const std::string e =
      error_of(write_scenario("com_on_axis", "model_overrides:\n  links:\n    pole:\n      com: [0, 0.2, 0]\n"));
  EXPECT_THAT(e, HasSubstr("com_on_axis.yaml:5: model_overrides: after model_overrides: "));
  EXPECT_THAT(e, HasSubstr("centre of mass lies on the pole axis"));
}

TEST(ScenarioNominal, PaperModelGivesTable1AndTheResolvedScenarioSaysSo) {
  const Scenario s = load_scenario("scenarios/lqr_balance.yaml");
  const NominalCartPole table1;
  EXPECT_EQ(s.nominal.nominal.cart_mass, table1.cart_mass);
  EXPECT_EQ(s.nominal.nominal.pole_inertia_com, table1.pole_inertia_com);
  EXPECT_EQ(s.nominal.nominal.gravity, table1.gravity);
  EXPECT_EQ(s.nominal.source, "model");
  const YAML::Node n = s.resolved["controller"]["nominal"];
  EXPECT_EQ(n["source"].Scalar(), "model");
  EXPECT_EQ(n["pole_inertia_com"].Scalar(), "0.016666666666666666");
  EXPECT_FALSE(s.resolved["controller"]["cart_mass"].IsDefined());
}

TEST(ScenarioNominal, ModelFreeControllersHaveNone) {
  const Scenario s = load_scenario("scenarios/paper_case1.yaml");
  EXPECT_FALSE(s.nominal.used);
  EXPECT_FALSE(s.resolved["controller"]["nominal"].IsDefined());
  EXPECT_THAT(error_of("scenarios/paper_case1.yaml", {"controller.nominal.pole_mass=0.3"}),
              HasSubstr("paper_case1.yaml: controller.nominal: controller type 'pct_rbfn' designs on no nominal model; "
                        "controller.nominal applies to lqr"));
}

TEST(ScenarioNominal, BlockSetsItOnPurposeAndTheRestComesFromTheModel) {
  const Scenario s = load_scenario(write_scenario("block", kLqr + "  nominal:\n    pole_mass: 0.25\n"),
                                   {"model_overrides.links.cart.mass=0.6"});
  EXPECT_EQ(s.nominal.source, "controller.nominal");
  EXPECT_EQ(s.nominal.nominal.pole_mass, 0.25);
  EXPECT_EQ(s.nominal.nominal.cart_mass, 0.6);  // from the (overridden) model
  EXPECT_EQ(s.nominal.plant.pole_mass, 0.2);
  EXPECT_FALSE(s.nominal.matches_plant());
  std::unique_ptr<Controller> holder;
  EXPECT_EQ(lqr_config(s, holder).nominal.pole_mass, 0.25);
  EXPECT_EQ(s.resolved["controller"]["nominal"]["source"].Scalar(), "controller.nominal");
}

TEST(ScenarioNominal, FlatKeysAreTheSameAsTheBlock) {
  const Scenario s = load_scenario(write_scenario("flat", kLqr + "  pole_mass: 0.25\n"));
  EXPECT_EQ(s.nominal.source, "controller.nominal");
  EXPECT_EQ(s.nominal.nominal.pole_mass, 0.25);
  EXPECT_FALSE(s.resolved["controller"]["pole_mass"].IsDefined());
  EXPECT_EQ(s.resolved["controller"]["nominal"]["pole_mass"].Scalar(), "0.25");
  EXPECT_THAT(error_of(write_scenario("both", kLqr + "  pole_mass: 0.25\n  nominal: {pole_mass: 0.3}\n")),
              HasSubstr("both.yaml:7: controller.nominal.pole_mass: also given as controller.pole_mass (" ));
}

TEST(ScenarioNominal, FromAnotherUrdfRelativeToTheScenario) {
  const fs::path variant = fs::absolute("models/cartpole_variant.urdf");
  const std::string file = write_scenario("urdf", kLqr + "  nominal:\n    urdf: variant.urdf\n");
  fs::copy_file(variant, fs::path(file).parent_path() / "variant.urdf", fs::copy_options::overwrite_existing);
  const Scenario s = load_scenario(file);
  EXPECT_EQ(s.nominal.source, "urdf " + (fs::path(file).parent_path() / "variant.urdf").string());
  EXPECT_NE(s.nominal.nominal.pole_mass, s.nominal.plant.pole_mass);
  EXPECT_THAT(error_of(write_scenario("urdf_missing", kLqr + "  nominal:\n    urdf: nowhere.urdf\n")),
              HasSubstr("urdf_missing.yaml:7: controller.nominal.urdf: nominal URDF not found"));
}

TEST(ScenarioNominal, ErrorsNameTheScenarioLine) {
  EXPECT_THAT(error_of(write_scenario("unknown_key", kLqr + "  nominal:\n    pole_mas: 0.3\n")),
              HasSubstr("unknown_key.yaml:7: controller.nominal.pole_mas: unknown key (did you mean 'pole_mass'?)"));
  EXPECT_THAT(error_of(write_scenario("negative", kLqr + "  nominal:\n    pole_mass: -0.3\n")),
              HasSubstr("negative.yaml:7: controller.nominal.pole_mass: must be finite and > 0 [kg] (got -0.3)"));
  EXPECT_THAT(error_of(write_scenario("not_a_number", kLqr + "  nominal:\n    gravity: abc\n")),
              HasSubstr("not_a_number.yaml:7: controller.nominal.gravity: expected a number [m/s^2], got 'abc'"));
  EXPECT_THAT(error_of(write_scenario("scalar", kLqr + "  nominal: model\n")),
              HasSubstr("scalar.yaml:6: controller.nominal: expected a mapping of keys, got 'model'"));
}

TEST(ScenarioNominal, ResolvedScenarioReloadsToTheSameNominalAndSource) {
  for (const std::string& body : {kLqr, kLqr + "  nominal: {pole_mass: 0.25}\n"}) {
    const Scenario first = load_scenario(write_scenario("first", body), {"model_overrides.links.pole.mass=0.3"});
    YAML::Emitter out;
    out << first.resolved;
    const fs::path again = fs::path(::testing::TempDir()) / "model_nominal_scenario_test" / "again.yaml";
    std::ofstream(again) << out.c_str() << "\n";
    const Scenario second = load_scenario(again.string());
    EXPECT_EQ(second.nominal.source, first.nominal.source);
    for (const NominalParameter& p : nominal_parameters()) {
      EXPECT_EQ(second.nominal.nominal.*p.member, first.nominal.nominal.*p.member) << p.name;
    }
    EXPECT_EQ(second.model.pole_body.mass, 0.3);
    // A model changed since the record: a nominal labelled 'model' no longer is.
    if (first.nominal.source == "model") {
      EXPECT_THAT(error_of(again.string(), {"model_overrides.links.pole.mass=0.4"}),
                  HasSubstr("controller.nominal.pole_mass: 0.3 kg differs from the model's 0.4 kg but source says "
                            "'model'"));
    }
  }
}

}  // namespace
}  // namespace cartpole
