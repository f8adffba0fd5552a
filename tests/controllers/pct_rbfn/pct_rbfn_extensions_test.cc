// The real-rig options of PCT-RBFN, each in isolation (docs/controller-extensions.md): the outer
// loop, the dead zone, sigma-modification and the projection of eta_hat, weight leakage.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>

#include "controllers/pct_rbfn/pct_rbfn_controller.h"
#include "cartpole/core/error.h"

namespace cartpole {
namespace {

// A deterministic wandering input: the controller is fed the same samples in each comparison.
std::vector<SensedState> samples(int n, double cart_offset = 0.0) {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> noise(0.0, 0.05);
  std::vector<SensedState> out;
  for (int k = 0; k < n; ++k) {
    const double t = 1e-3 * k;
    out.push_back({t, cart_offset, 0.0, 0.2 * std::cos(3 * t) + noise(rng), -0.6 * std::sin(3 * t) + noise(rng)});
  }
  return out;
}

TEST(PctRbfnOuterLoop, LeavesTheInnerLoopUnchangedWithTheCartAtTheCentre) {
  PctRbfnConfig with = PctRbfnConfig{};
  with.outer_loop = true;
  PctRbfnController paper(PctRbfnConfig{}), extended(with);
  for (const SensedState& s : samples(2000)) {
    ASSERT_EQ(paper.update(s), extended.update(s));  // bit for bit: theta_d = 0 exactly
  }
  EXPECT_EQ(extended.last_signals().theta_ref, 0.0);
  EXPECT_EQ(extended.channel_names().back(), "theta_ref_dot");
  EXPECT_EQ(paper.channel_names().size() + 2, extended.channel_names().size());
}

TEST(PctRbfnOuterLoop, LeansThePoleTowardTheCentreWithinItsLimit) {
  PctRbfnConfig c;
  c.outer_loop = true;
  PctRbfnController controller(c);
  controller.update({0.0, 0.5, 0.0, 0.0, 0.0});  // cart 0.5 m right of centre, at rest
  // The filter starts at its input: no start transient for a cart that starts off centre.
  EXPECT_DOUBLE_EQ(controller.last_signals().theta_ref, -c.outer_kx * 0.5);
  EXPECT_DOUBLE_EQ(controller.last_signals().theta_ref_dot, 0.0);
  // Moving away fast: the command saturates at -limit, theta_d follows it through the low-pass and
  // never passes the limit.
  double previous = controller.last_signals().theta_ref;
  for (int k = 1; k <= 5000; ++k) {
    controller.update({1e-3 * k, 0.5, 2.0, 0.0, 0.0});
    const double theta_d = controller.last_signals().theta_ref;
    ASSERT_LE(theta_d, previous);
    ASSERT_GE(theta_d, -c.outer_theta_limit);
    previous = theta_d;
  }
  EXPECT_NEAR(previous, -c.outer_theta_limit, 1e-6);
  // The cascade regulates theta - theta_d: sigma2 = k1 zeta1 + (theta - theta_d).
  PctRbfnController fresh(c);
  fresh.update({0.0, 0.5, 0.0, 0.1, 0.0});
  EXPECT_DOUBLE_EQ(fresh.last_signals().sigma2, 0.1 + c.outer_kx * 0.5);
}

TEST(PctRbfnOuterLoop, FiltersTheCommandAndTracksItsDerivative) {
  PctRbfnConfig c;
  c.outer_loop = true;
  PctRbfnController controller(c);
  controller.update({0.0, 0.0, 0.0, 0.0, 0.0});
  EXPECT_EQ(controller.last_signals().theta_ref, 0.0);
  // A step of the command to -kx * 0.2 m: theta_d starts at 0 with the slope (command - 0) / tau,
  // and after n periods is command * (1 - exp(-n dt / tau)): the exact first-order response.
  const double command = -c.outer_kx * 0.2, tau = c.outer_filter_time_constant;
  controller.update({0.001, 0.2, 0.0, 0.0, 0.0});
  EXPECT_DOUBLE_EQ(controller.last_signals().theta_ref, 0.0);
  EXPECT_DOUBLE_EQ(controller.last_signals().theta_ref_dot, command / tau);
  // nu3 = theta_dot - theta_d_dot enters sigma3 = nu3 + k1 nu2 + k2 sigma2 (nu1 = nu2 = 0 here).
  EXPECT_DOUBLE_EQ(controller.last_signals().sigma3, -command / tau);
  for (int k = 2; k <= 301; ++k) controller.update({1e-3 * k, 0.2, 0.0, 0.0, 0.0});
  EXPECT_NEAR(controller.last_signals().theta_ref, command * -std::expm1(-300 * c.dt / tau), 1e-12);
  EXPECT_NEAR(controller.last_signals().theta_ref_dot,
              (command - controller.last_signals().theta_ref) / tau, 1e-12);
  // reset() forgets the filter state.
  controller.reset();
  controller.update({0.0, 0.2, 0.0, 0.0, 0.0});
  EXPECT_DOUBLE_EQ(controller.last_signals().theta_ref, command);
}

TEST(PctRbfnEtaDeadZone, DoesNothingAboveTheFloorAndStopsAdaptationBelowIt) {
  PctRbfnConfig dz;
  dz.eta_dead_zone = 1e-3;
  // Above the floor (|sigma3| of these samples is ~1): identical to the paper's law.
  PctRbfnController paper(PctRbfnConfig{}), with(dz);
  for (const SensedState& s : samples(200)) {
    const double a = paper.update(s), b = with.update(s);
    if (std::abs(paper.last_signals().sigma3) > dz.eta_dead_zone) {
      ASSERT_EQ(a, b);
    }
  }
  // Inside the floor: eta_hat does not move.
  PctRbfnController still(dz);
  for (int k = 0; k < 100; ++k) still.update({1e-3 * k, 0.0, 0.0, 0.0, 0.0});  // sigma3 = 0
  still.update({0.1, 0.0, 0.0, 1e-5, 0.0});
  EXPECT_LE(std::abs(still.last_signals().sigma3), dz.eta_dead_zone);
  EXPECT_EQ(still.eta_hat(), 0.0);
}

TEST(PctRbfnEtaLeakage, DecaysEtaHatAtTheStatedRateWithSigmaZero) {
  PctRbfnConfig c;
  c.initial_eta_hat = 2.0;
  c.eta_leakage = 0.5;  // 1/s
  PctRbfnController controller(c);
  const int steps = 2000;  // 2 s at dt = 1 ms
  for (int k = 0; k < steps; ++k) controller.update({1e-3 * k, 0.0, 0.0, 0.0, 0.0});
  // Forward Euler of d eta/dt = -0.5 eta: (1 - 0.5 dt)^n, within 1e-3 relative of e^{-1}.
  EXPECT_NEAR(controller.eta_hat(), 2.0 * std::pow(1.0 - 0.5e-3, steps), 1e-12);
  EXPECT_NEAR(controller.eta_hat(), 2.0 * std::exp(-1.0), 2e-3 * 2.0 * std::exp(-1.0));
}

TEST(PctRbfnEtaProjection, HoldsTheBound) {
  PctRbfnConfig c;
  c.eta_max = 0.3;
  PctRbfnController controller(c);
  for (const SensedState& s : samples(5000)) {
    controller.update(s);
    ASSERT_LE(controller.eta_hat(), 0.3);
  }
  EXPECT_EQ(controller.eta_hat(), 0.3);  // the paper's law would have passed it
  PctRbfnController paper{PctRbfnConfig{}};
  for (const SensedState& s : samples(5000)) paper.update(s);
  EXPECT_GT(paper.eta_hat(), 0.3);
}

TEST(PctRbfnWeightLeakage, PullsTheWeightsBackTowardTheirInitialValues) {
  PctRbfnConfig c;
  c.weight_leakage = 2.0;
  PctRbfnController leaky(c), paper{PctRbfnConfig{}};
  for (const SensedState& s : samples(3000)) {
    leaky.update(s);
    paper.update(s);
  }
  EXPECT_LT(leaky.p_hat().norm(), paper.p_hat().norm());
}

TEST(PctRbfnFrictionCompensation, AddsTheSmoothSignOfTheCartVelocityToTheForceAndNothingElse) {
  PctRbfnConfig fc;
  fc.friction_compensation = 0.8;
  fc.friction_velocity = 0.02;
  PctRbfnController paper(PctRbfnConfig{}), with(fc);
  std::vector<SensedState> inputs = samples(500);
  for (std::size_t k = 0; k < inputs.size(); ++k) inputs[k].x_dot = 0.05 * std::sin(0.01 * static_cast<double>(k));
  for (const SensedState& s : inputs) {
    const double a = paper.update(s), b = with.update(s);
    ASSERT_EQ(b, a + 0.8 * std::tanh(s.x_dot / 0.02));  // F = -u + f_c tanh(x_dot / v)
    ASSERT_EQ(paper.last_signals().u, with.last_signals().u);  // the cascade and its adaptation are untouched
    ASSERT_EQ(paper.eta_hat(), with.eta_hat());
  }
  // Off by default, and then the sensed x_dot is not read at all.
  PctRbfnController off(PctRbfnConfig{});
  EXPECT_TRUE(std::isfinite(off.update({0.0, 0.0, std::nan(""), 0.1, 0.0})));
  PctRbfnController on(fc);
  EXPECT_THROW(on.update({0.0, 0.0, std::nan(""), 0.1, 0.0}), ControllerFault);
}

TEST(PctRbfnExtensions, ConfigurationIsValidated) {
  // Each case: the field the error must name, and how it makes the default configuration bad.
  const std::vector<std::pair<std::string, std::function<void(PctRbfnConfig&)>>> cases = {
      {"outer_theta_limit", [](PctRbfnConfig& c) { c.outer_theta_limit = 0.0; }},
      {"outer_filter_time_constant", [](PctRbfnConfig& c) { c.outer_filter_time_constant = 0.0; }},
      {"friction_compensation", [](PctRbfnConfig& c) { c.friction_compensation = -1.0; }},
      {"friction_velocity", [](PctRbfnConfig& c) { c.friction_velocity = 0.0; }},
      {"eta_max", [](PctRbfnConfig& c) { c.eta_max = -1.0; }},
      {"initial_eta_hat", [](PctRbfnConfig& c) { c.eta_max = 1.0, c.initial_eta_hat = 2.0; }},
      {"eta_dead_zone", [](PctRbfnConfig& c) { c.eta_dead_zone = -1.0; }},
  };
  for (const auto& [field, make_bad] : cases) {
    PctRbfnConfig c;
    make_bad(c);
    try {
      PctRbfnController controller(c);
      ADD_FAILURE() << field;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace cartpole
