#include "controllers/pct_rbfn/pct_rbfn_config.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace cartpole {
namespace {

using ::testing::HasSubstr;

std::string validation_error(const PctRbfnConfig& config) {
  try {
    config.validate();
  } catch (const Error& error) {
    return error.what();
  }
  return "";
}

TEST(PctRbfnConfig, DefaultsAreTheCanonicalSetOfControllerMd) {
  const PctRbfnConfig c;
  EXPECT_NO_THROW(c.validate());
  EXPECT_EQ(c.dt, 1e-3);
  // Gains (30).
  EXPECT_EQ(c.r1, 10.0);
  EXPECT_EQ(c.r2, 5.0);
  EXPECT_EQ(c.r3, 4.0);
  EXPECT_EQ(c.k1, 12.0);
  EXPECT_EQ(c.k2, 9.0);
  EXPECT_EQ(c.k3, 6.0);
  EXPECT_EQ(c.rbf_inputs, (std::vector<RbfInput>{RbfInput::theta, RbfInput::theta_dot}));
  EXPECT_EQ(c.rbf_nodes, 5);
  EXPECT_EQ(c.rbf_centres,
            (std::vector<std::vector<double>>{{-1, -1}, {-0.5, -0.5}, {0, 0}, {0.5, 0.5}, {1, 1}}));
  EXPECT_EQ(c.rbf_width, 1.0);
  EXPECT_EQ(c.initial_p_weight, 0.0);
  EXPECT_EQ(c.initial_t_weight, 1.0);
  EXPECT_EQ(c.initial_eta_hat, 0.0);
  EXPECT_EQ(c.robust_term, RobustTerm::tanh);
  EXPECT_EQ(c.epsilon, 0.05);
  EXPECT_EQ(c.ghat_min, 1.0);
  EXPECT_TRUE(c.ghat_clamp);
  EXPECT_TRUE(c.ghat_projection);
}

TEST(PctRbfnConfig, PaperLiteralPresetIsThePrintedPaper) {
  const PctRbfnConfig c = PctRbfnConfig::paper_literal();
  EXPECT_EQ(c.robust_term, RobustTerm::paper_printed);
  EXPECT_FALSE(c.ghat_clamp);
  EXPECT_FALSE(c.ghat_projection);
  EXPECT_EQ(c.k1, PctRbfnConfig{}.k1);
  EXPECT_NO_THROW(c.validate());
}

TEST(PctRbfnConfig, BadValuesNameTheField) {
  auto with = [](auto change) {
    PctRbfnConfig c;
    change(c);
    return validation_error(c);
  };
  EXPECT_THAT(with([](PctRbfnConfig& c) { c.rbf_width = 0.0; }), HasSubstr("controller.rbf_width: must be finite and > 0"));
  EXPECT_THAT(with([](PctRbfnConfig& c) { c.rbf_width = -1.0; }), HasSubstr("controller.rbf_width"));
  EXPECT_THAT(with([](PctRbfnConfig& c) { c.ghat_min = 0.0; }), HasSubstr("controller.ghat_min: must be finite and > 0"));
  EXPECT_THAT(with([](PctRbfnConfig& c) { c.k2 = std::nan(""); }), HasSubstr("controller.k2"));
  EXPECT_THAT(with([](PctRbfnConfig& c) { c.r1 = std::numeric_limits<double>::infinity(); }), HasSubstr("controller.r1"));
  EXPECT_THAT(with([](PctRbfnConfig& c) { c.dt = 0.0; }), HasSubstr("controller.dt"));
  EXPECT_THAT(with([](PctRbfnConfig& c) { c.epsilon = -0.1; }), HasSubstr("controller.epsilon"));
  EXPECT_THAT(with([](PctRbfnConfig& c) { c.initial_eta_hat = -1.0; }), HasSubstr("controller.initial_eta_hat"));
  EXPECT_THAT(with([](PctRbfnConfig& c) { c.initial_p_weight = std::nan(""); }), HasSubstr("controller.initial_p_weight"));
  EXPECT_THAT(with([](PctRbfnConfig& c) { c.rbf_centres[1] = {0.5}; }),
              HasSubstr("controller.rbf_centres: row 1 has 1 entries, expected one per RBF input (2)"));
  EXPECT_THAT(with([](PctRbfnConfig& c) { c.rbf_centres[4][0] = std::nan(""); }),
              HasSubstr("controller.rbf_centres: row 4 entry 0 must be finite [rad]"));
  EXPECT_THAT(with([](PctRbfnConfig& c) { c.rbf_nodes = 6; }),
              HasSubstr("controller.rbf_centres: expected rbf_nodes = 6 rows, got 5"));
  EXPECT_THAT(with([](PctRbfnConfig& c) { c.rbf_nodes = 0; }), HasSubstr("controller.rbf_nodes: must be >= 1"));
  EXPECT_THAT(with([](PctRbfnConfig& c) { c.rbf_inputs.clear(); }), HasSubstr("controller.rbf_inputs"));
  EXPECT_THAT(with([](PctRbfnConfig& c) { c.rbf_inputs = {RbfInput::theta, RbfInput::theta}; }),
              HasSubstr("controller.rbf_inputs: lists 'theta' twice"));
  // g_hat(0) must have the sign of g when the protection is on.
  EXPECT_THAT(with([](PctRbfnConfig& c) { c.initial_t_weight = 0.0; }),
              HasSubstr("controller.initial_t_weight: must be > 0 so that g_hat(0) has the sign of g"));
  EXPECT_THAT(with([](PctRbfnConfig& c) { c.initial_t_weight = -1.0; c.ghat_clamp = false; }),
              HasSubstr("controller.initial_t_weight"));
}

// A setting the chosen law never reads would be silently ignored; at its default it is what a
// resolved scenario lists for every field, and passes.
TEST(PctRbfnConfig, SettingsTheChosenLawDoesNotReadAreRefused) {
  auto with = [](auto change) {
    PctRbfnConfig c;
    change(c);
    return validation_error(c);
  };
  EXPECT_THAT(with([](PctRbfnConfig& c) { c.robust_term = RobustTerm::sign, c.epsilon = 0.1; }),
              HasSubstr("controller.epsilon: applies only to robust_term tanh or sat, and robust_term is sign"));
  EXPECT_THAT(with([](PctRbfnConfig& c) { c.robust_term = RobustTerm::paper_printed, c.epsilon = 0.1; }),
              HasSubstr("robust_term is paper_printed"));
  EXPECT_THAT(with([](PctRbfnConfig& c) { c.outer_kv = 0.3; }),
              HasSubstr("controller.outer_kv: applies only with outer_loop: true, and the outer loop is off"));
  EXPECT_THAT(with([](PctRbfnConfig& c) { c.outer_theta_limit = 0.2; }), HasSubstr("controller.outer_theta_limit"));
  EXPECT_THAT(with([](PctRbfnConfig& c) { c.friction_velocity = 0.02; }),
              HasSubstr("controller.friction_velocity: applies only with friction_compensation > 0"));
  PctRbfnConfig at_defaults;
  at_defaults.robust_term = RobustTerm::sign;
  EXPECT_NO_THROW(at_defaults.validate());
  PctRbfnConfig with_outer_loop;
  with_outer_loop.outer_loop = true;
  with_outer_loop.outer_kv = 0.3;
  EXPECT_NO_THROW(with_outer_loop.validate());
}

TEST(PctRbfnConfig, FieldsAreSetByNameFromText) {
  const auto& fields = pct_rbfn_config_fields();
  PctRbfnConfig c;
  set_config_field(fields, c, "robust_term", "sat");
  set_config_field(fields, c, "ghat_min", "0.5");
  set_config_field(fields, c, "ghat_clamp", "false");
  set_config_field(fields, c, "k3", "7");
  set_config_field(fields, c, "rbf_inputs", "zeta1, theta, theta_dot");
  set_config_field(fields, c, "rbf_nodes", "2");
  set_config_field(fields, c, "rbf_centres", "0, 0, 0; 1, 1, 1");
  EXPECT_EQ(c.robust_term, RobustTerm::sat);
  EXPECT_EQ(c.ghat_min, 0.5);
  EXPECT_FALSE(c.ghat_clamp);
  EXPECT_EQ(c.k3, 7.0);
  EXPECT_EQ(c.rbf_inputs.size(), 3u);
  EXPECT_EQ(c.rbf_centres, (std::vector<std::vector<double>>{{0, 0, 0}, {1, 1, 1}}));
  EXPECT_NO_THROW(c.validate());
}

TEST(PctRbfnConfig, UnknownFieldsAndBadTextAreErrors) {
  const auto& fields = pct_rbfn_config_fields();
  PctRbfnConfig c;
  auto error = [&](const char* name, const char* text) {
    try {
      set_config_field(fields, c, name, text);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_THAT(error("ghat_minimum", "1"), HasSubstr("controller.ghat_minimum: unknown field (expected one of: dt, r1"));
  EXPECT_THAT(error("robust_term", "signum"),
              HasSubstr("controller.robust_term: expected one of tanh, sign, sat, paper_printed, got 'signum'"));
  EXPECT_THAT(error("rbf_inputs", "theta, x"), HasSubstr("controller.rbf_inputs: expected RBF inputs among"));
  EXPECT_THAT(error("rbf_nodes", "-3"), HasSubstr("controller.rbf_nodes: must be a positive integer"));
  EXPECT_THAT(error("k1", "twelve"), HasSubstr("controller.k1: expected a real number, got 'twelve'"));
}

TEST(PctRbfnConfig, EveryFieldReadsBackWhatWasSet) {
  // get -> set -> get is the identity for every field, so a resolved config can be written out
  // and read back; names are unique and documented.
  const auto& fields = pct_rbfn_config_fields();
  const PctRbfnConfig original = PctRbfnConfig::paper_literal();
  PctRbfnConfig copy;
  for (const auto& field : fields) {
    EXPECT_FALSE(field.description.empty()) << field.name;
    set_config_field(fields, copy, field.name, field.get(original));
    for (const auto& other : fields) {
      if (&other != &field) {
        EXPECT_NE(other.name, field.name);
      }
    }
  }
  for (const auto& field : fields) EXPECT_EQ(field.get(copy), field.get(original)) << field.name;
  EXPECT_EQ(fields.size(), 30u);  // one per PctRbfnConfig member
}

TEST(PctRbfnConfig, DiagonalCentres) {
  EXPECT_EQ(diagonal_centres(3, 2, -1.0, 1.0), (std::vector<std::vector<double>>{{-1, -1}, {0, 0}, {1, 1}}));
  EXPECT_EQ(diagonal_centres(1, 1, -1.0, 3.0), (std::vector<std::vector<double>>{{1.0}}));
}

}  // namespace
}  // namespace cartpole
