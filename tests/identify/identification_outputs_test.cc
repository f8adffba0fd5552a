#include "src/identify/identification_outputs.h"

#include <gtest/gtest.h>

#include <sstream>

#include "cartpole/model/urdf_loader.h"

namespace cartpole::identify {
namespace {

// A result as identify() leaves it: cart mass measured, pole mass fixed, pole COM not identifiable.
IdentificationResult hand_made_result() {
  IdentificationResult r;
  r.model_path = "models/cartpole.urdf";
  r.model = load_model(r.model_path);
  const ParameterValues model = model_parameter_values(r.model);
  for (const ParameterInfo& pi : parameter_table()) r.parameters.push_back({pi.key, at(model, pi.key), at(model, pi.key)});
  auto& cart = r.parameters[static_cast<size_t>(ParameterKey::cart_mass)];
  cart.value = 0.7;
  cart.role = ParameterResult::Role::fitted;
  cart.standard_error = 0.01;
  auto& pole = r.parameters[static_cast<size_t>(ParameterKey::pole_mass)];
  pole.value = 0.118;
  pole.role = ParameterResult::Role::fixed;
  auto& com = r.parameters[static_cast<size_t>(ParameterKey::pole_com)];
  com.value = 0.4;
  com.role = ParameterResult::Role::fitted;
  com.identifiable = false;
  r.fitted = {ParameterKey::cart_mass, ParameterKey::pole_com};
  r.covariance = Eigen::Matrix2d::Identity() * 1e-4;
  r.singular_values = Eigen::Vector2d(1.0, 1e-9);
  r.combinations.push_back({"M + m", "kg", 0.818, 0.01, true, true});
  r.notes.push_back("pole.com is NOT identifiable from these logs");
  return r;
}

TEST(IdentificationOutputs, IdentifiedYamlHoldsTheMeasuredAndFixedValuesOnly) {
  const std::string yaml = identified_yaml(hand_made_result());
  EXPECT_NE(yaml.find("#   cart.mass = 0.7 ± 0.0195996398 kg\n"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("#   pole.mass = 0.118 kg (fixed with --fix, not measured)\n"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("#   pole.com: NOT identifiable from these logs (not written below; --fix it)\n"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("#   M + m = 0.818 ± 0.0195996398 kg\n"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("model_overrides:\n  links:\n    cart:\n      mass: 0.7\n    pole:\n      mass: 0.118\n"), std::string::npos) << yaml;
  EXPECT_EQ(yaml.find("      com: ["), std::string::npos) << "a value that is not measured is never written: " << yaml;
}

TEST(IdentificationOutputs, FitJsonNeverGivesAValueForAParameterTheDataCannotDetermine) {
  const nlohmann::ordered_json fit = fit_json(hand_made_result());
  const nlohmann::ordered_json& com = fit["parameters"][static_cast<size_t>(ParameterKey::pole_com)];
  EXPECT_EQ(com["key"], "pole.com");
  EXPECT_TRUE(com["value"].is_null());
  EXPECT_FALSE(com["identifiable"].get<bool>());
  const nlohmann::ordered_json& cart = fit["parameters"][0];
  EXPECT_EQ(cart["value"], 0.7);
  EXPECT_NEAR(cart["interval_95"][1].get<double>(), 0.7 + 1.959963984540054 * 0.01, 1e-15);
  // The correlation of the identifiable parameter with the unidentifiable one is not a number.
  EXPECT_EQ(fit["correlation"][0][0], 1.0);
  EXPECT_TRUE(fit["correlation"][0][1].is_null());
  EXPECT_EQ(fit["scaled_jacobian_singular_values"].size(), 2u);
  std::ostringstream summary;
  print_summary(hand_made_result(), summary);
  EXPECT_NE(summary.str().find("  pole.com: NOT identifiable\n"), std::string::npos) << summary.str();
}

}  // namespace
}  // namespace cartpole::identify
