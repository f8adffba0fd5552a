// nominal_from_model() is the model's linearization about upright: Table 1 to the last bit for the
// paper's model, and the finite-difference linearization of the closed-form plant for every
// accepted model. resolve_controller_nominal() is the one place a nominal is resolved.
#include "src/scenario/controller_nominal.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "cartpole/core/error.h"
#include "src/model/model_overrides.h"
#include "cartpole/model/urdf_loader.h"
#include "src/plant/analytic_plant.h"

namespace cartpole {
namespace {

using ::testing::HasSubstr;

TEST(NominalFromModel, PaperModelIsTable1ToTheLastBit) {
  const NominalCartPole n = nominal_from_model(load_model("models/cartpole.urdf"), 9.8);
  const NominalCartPole table1;
  EXPECT_EQ(n.cart_mass, table1.cart_mass);
  EXPECT_EQ(n.pole_mass, table1.pole_mass);
  EXPECT_EQ(n.pole_com_distance, table1.pole_com_distance);
  EXPECT_EQ(n.pole_inertia_com, table1.pole_inertia_com);
  EXPECT_EQ(n.gravity, table1.gravity);
  EXPECT_NEAR(n.pole_inertia_com, 0.2 * 1.0 / 12.0, 1e-15);
}

TEST(NominalFromModel, GravityIsTheScenariosGravity) {
  EXPECT_EQ(nominal_from_model(load_model("models/cartpole.urdf"), 3.7).gravity, 3.7);
}

// A, B of the closed-form plant by central differences about upright.
LinearCartPole finite_difference_linearization(const ModelDescription& model, double gravity) {
  AnalyticPlantConfig config;
  config.gravity_W = Eigen::Vector3d(0, 0, -gravity);
  AnalyticPlant plant(model, config);
  auto f = [&](const Eigen::Vector4d& s, double force) {
    PlantInput input;
    input.cart_force = force;
    return plant.accelerations(JointState{s[0], s[1], s[2], s[3]}, input);
  };
  constexpr double h = 1e-6;
  LinearCartPole linear;
  linear.A.setZero();
  linear.A(0, 1) = 1.0;
  linear.A(2, 3) = 1.0;
  for (int i = 0; i < 4; ++i) {
    Eigen::Vector4d plus = Eigen::Vector4d::Zero(), minus = Eigen::Vector4d::Zero();
    plus[i] = h;
    minus[i] = -h;
    const Eigen::Vector2d d = (f(plus, 0.0) - f(minus, 0.0)) / (2 * h);
    linear.A(1, i) = d[0];
    linear.A(3, i) = d[1];
  }
  const Eigen::Vector2d d = (f(Eigen::Vector4d::Zero(), h) - f(Eigen::Vector4d::Zero(), -h)) / (2 * h);
  linear.B << 0, d[0], 0, d[1];
  return linear;
}

TEST(NominalFromModel, MatchesTheClosedFormPlantsLinearizationForEveryAcceptedModel) {
  std::vector<std::string> files = {"models/cartpole.urdf", "models/cartpole_variant.urdf"};
  for (const auto& entry : std::filesystem::directory_iterator("tests/data/urdf/accepted")) {
    if (entry.path().extension() == ".urdf") files.push_back(entry.path().string());
  }
  ASSERT_GE(files.size(), 10u);
  for (const std::string& file : files) {
    SCOPED_TRACE(file);
    const ModelDescription model = load_model(file);
    const LinearCartPole expected = finite_difference_linearization(model, 9.81);
    const NominalCartPole nominal = nominal_from_model(model, 9.81);
    const LinearCartPole linear = linearize_upright(nominal);
    EXPECT_LT((linear.A - expected.A).cwiseAbs().maxCoeff(), 1e-6) << "A\n" << linear.A << "\nexpected\n" << expected.A;
    EXPECT_LT((linear.B - expected.B).cwiseAbs().maxCoeff(), 1e-6) << "B\n" << linear.B.transpose()
                                                                    << "\nexpected\n" << expected.B.transpose();
    EXPECT_NO_THROW(validate_nominal(nominal));
  }
}

TEST(NominalFromModel, FollowsModelOverrides) {
  ModelDescription model = load_model("models/cartpole.urdf");
  ModelOverrides overrides;
  LinkOverride pole;
  pole.link = "pole";
  pole.mass = 0.3;
  pole.com = Eigen::Vector3d(0, 0, 0.6);
  overrides.links.push_back(pole);
  apply_model_overrides(model, overrides);
  const NominalCartPole n = nominal_from_model(model, 9.8);
  EXPECT_EQ(n.pole_mass, 0.3);
  EXPECT_NEAR(n.pole_com_distance, 0.6, 1e-15);
  EXPECT_EQ(n.cart_mass, 0.5);
}

TEST(ResolveControllerNominal, DefaultIsTheModel) {
  const ModelDescription model = load_model("models/cartpole.urdf");
  const NominalReport report = resolve_controller_nominal(model, 9.8, NominalRequest{});
  EXPECT_TRUE(report.used);
  EXPECT_EQ(report.source, "model");
  EXPECT_TRUE(report.given.empty());
  EXPECT_TRUE(report.matches_plant());
  ASSERT_EQ(report.differences.size(), 5u);
  EXPECT_EQ(report.summary_lines()[0], "cart_mass 0.5 kg (= plant)");
}

TEST(ResolveControllerNominal, GivenValuesReplaceTheirParametersOnly) {
  const ModelDescription model = load_model("models/cartpole.urdf");
  NominalRequest request;
  request.values = {{"pole_mass", 0.25, SourceLocation{"s.yaml", 9, 0, "controller.nominal.pole_mass", ""}}};
  const NominalReport report = resolve_controller_nominal(model, 9.8, request);
  EXPECT_EQ(report.source, "controller.nominal");
  EXPECT_EQ(report.nominal.pole_mass, 0.25);
  EXPECT_EQ(report.nominal.cart_mass, 0.5);
  EXPECT_EQ(report.plant.pole_mass, 0.2);
  EXPECT_FALSE(report.matches_plant());
  ASSERT_TRUE(report.differences[1].relative);
  EXPECT_NEAR(*report.differences[1].relative, 0.25, 1e-12);
  EXPECT_EQ(report.summary_lines()[1], "pole_mass 0.25 kg (plant 0.2 kg, +25%)");
}

TEST(ResolveControllerNominal, FromAnotherUrdf) {
  const ModelDescription model = load_model("models/cartpole.urdf");
  NominalRequest request;
  request.urdf = std::filesystem::absolute("models/cartpole_variant.urdf").string();
  const NominalReport report = resolve_controller_nominal(model, 9.8, request);
  EXPECT_EQ(report.source, "urdf " + *request.urdf);
  const NominalCartPole variant = nominal_from_model(load_model("models/cartpole_variant.urdf"), 9.8);
  EXPECT_EQ(report.nominal.pole_mass, variant.pole_mass);
  EXPECT_EQ(report.nominal.pole_com_distance, variant.pole_com_distance);
  request.values = {{"gravity", 9.81, SourceLocation{"", 0, 0, "w", ""}}};
  EXPECT_EQ(resolve_controller_nominal(model, 9.8, request).source, "urdf " + *request.urdf + " + controller.nominal");
}

TEST(ResolveControllerNominal, BadValuesAreNamedAtTheirLine) {
  const ModelDescription model = load_model("models/cartpole.urdf");
  NominalRequest request;
  request.values = {{"pole_mass", -1.0, SourceLocation{"s.yaml", 9, 0, "controller.nominal.pole_mass", ""}}};
  try {
    resolve_controller_nominal(model, 9.8, request);
    FAIL();
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("s.yaml:9: controller.nominal.pole_mass: must be finite and > 0 [kg] (got -1)"));
    // Restated at the value's place as data, not by splicing texts.
    ASSERT_TRUE(e.location());
    EXPECT_EQ(e.location()->file, "s.yaml");
    EXPECT_EQ(e.location()->line, 9);
    EXPECT_EQ(e.location()->key, "controller.nominal.pole_mass");
    EXPECT_EQ(e.message(), "must be finite and > 0 [kg] (got -1)");
  }
}

TEST(ResolveControllerNominal, RecordedSourceModelMustStillBeTrue) {
  const ModelDescription model = load_model("models/cartpole.urdf");
  NominalRequest request;
  request.recorded_source = "model";
  request.source_where = SourceLocation{"s.yaml", 8, 0, "controller.nominal.source", ""};
  const NominalCartPole table1;
  const auto at = [](const char* key) { return SourceLocation{"", 0, 0, key, ""}; };
  request.values = {{"cart_mass", table1.cart_mass, at("a")}, {"pole_mass", table1.pole_mass, at("b")},
                    {"pole_com_distance", table1.pole_com_distance, at("c")},
                    {"pole_inertia_com", table1.pole_inertia_com, at("d")}, {"gravity", table1.gravity, at("e")}};
  const NominalReport report = resolve_controller_nominal(model, 9.8, request);
  EXPECT_EQ(report.source, "model");
  EXPECT_TRUE(report.matches_plant());
  request.values[1].value = 0.3;
  EXPECT_THROW(
      {
        try {
          resolve_controller_nominal(model, 9.8, request);
        } catch (const Error& e) {
          EXPECT_THAT(e.what(), HasSubstr("b: 0.3 kg differs from the model's 0.2 kg but source says 'model'"));
          throw;
        }
      },
      Error);
  request.values.pop_back();
  EXPECT_THROW(
      {
        try {
          resolve_controller_nominal(model, 9.8, request);
        } catch (const Error& e) {
          EXPECT_THAT(e.what(), HasSubstr("s.yaml:8: controller.nominal.source: a recorded source"));
          throw;
        }
      },
      Error);
}

}  // namespace
}  // namespace cartpole
