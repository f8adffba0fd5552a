// Run states (issue 24): a run continued from a RunState captured at step k gives the rest of the
// uninterrupted run's tape bit for bit, for both engines, both Bullet integrators, every built-in
// controller, sensor noise, delay and finite-difference velocities, a saturating rate-limited
// actuator, the paper's φ, joint damping and Coulomb stick-slip, a model whose upright is q = π,
// and a control period of several physics steps (a capture between two control updates).
#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include "cartpole/core/error.h"
#include "cartpole/run/scenario_run.h"
#include "src/scenario/scenario.h"

namespace cartpole {
namespace {

struct Case {
  std::string name;
  std::string scenario;
  std::vector<std::string> overrides;
};

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Row `row` of `tape` against row `row + offset` of `reference`, every column.
void expect_same_rows(const Tape& reference, size_t offset, const Tape& tape, const std::string& what) {
  ASSERT_EQ(tape.rows() + offset, reference.rows()) << what;
  const size_t d = tape.disturbance_columns.size(), c = tape.controller_channels.size();
  ASSERT_EQ(d, reference.disturbance_columns.size());
  ASSERT_EQ(c, reference.controller_channels.size());
  for (size_t i = 0; i < tape.rows(); ++i) {
    const size_t j = i + offset;
    const auto& a = tape.true_state[i];
    const auto& b = reference.true_state[j];
    const auto& sa = tape.sensed[i];
    const auto& sb = reference.sensed[j];
    const auto& la = tape.joint_loads[i];
    const auto& lb = reference.joint_loads[j];
    bool same = same_bits(tape.t[i], reference.t[j]) && same_bits(a.x, b.x) && same_bits(a.x_dot, b.x_dot) &&
                same_bits(a.theta, b.theta) && same_bits(a.theta_dot, b.theta_dot) && same_bits(sa.t, sb.t) &&
                same_bits(sa.x, sb.x) && same_bits(sa.x_dot, sb.x_dot) && same_bits(sa.theta, sb.theta) &&
                same_bits(sa.theta_dot, sb.theta_dot) && same_bits(tape.force_command[i], reference.force_command[j]) &&
                same_bits(tape.force_applied[i], reference.force_applied[j]) &&
                tape.actuator_limiting[i] == reference.actuator_limiting[j] &&
                same_bits(la.cart_damping, lb.cart_damping) && same_bits(la.cart_friction, lb.cart_friction) &&
                same_bits(la.pole_damping, lb.pole_damping) && same_bits(la.pole_friction, lb.pole_friction) &&
                la.cart_stuck == lb.cart_stuck && la.pole_stuck == lb.pole_stuck;
    for (size_t k = 0; k < d; ++k) {
      same = same && same_bits(tape.disturbance_values[i * d + k], reference.disturbance_values[j * d + k]);
    }
    for (size_t k = 0; k < c; ++k) {
      same = same && same_bits(tape.controller_values[i * c + k], reference.controller_values[j * c + k]);
    }
    ASSERT_TRUE(same) << what << ": row " << j << " (t = " << reference.t[j] << ") differs";
  }
}

class RunStateFork : public ::testing::TestWithParam<Case> {};

TEST_P(RunStateFork, ContinuesBitIdenticalFromEveryCapturedStep) {
  const Case& c = GetParam();
  const std::vector<long long> steps = {1, 2, 777, 1500, 2999};
  const ScenarioRun plain = run_scenario(load_scenario(c.scenario, c.overrides));
  std::vector<RunState> states;
  RunStateOptions capture;
  capture.capture = StateCapture{steps, [&](const RunState& s) { states.push_back(s); }};
  const ScenarioRun captured = run_scenario(load_scenario(c.scenario, c.overrides), nullptr, capture);
  // Capturing does not change the run.
  expect_same_rows(plain.result.tape, 0, captured.result.tape, c.name + ", captured vs plain");
  ASSERT_EQ(captured.result.status, plain.result.status);
  ASSERT_EQ(states.size(), steps.size()) << c.name << ": the run ended at t = " << plain.result.t_end;
  for (const RunState& state : states) {
    RunStateOptions from;
    from.from = &state;
    const ScenarioRun forked = run_scenario(load_scenario(c.scenario, c.overrides), nullptr, from);
    EXPECT_EQ(forked.result.status, plain.result.status);
    EXPECT_EQ(forked.result.t_end, plain.result.t_end);
    expect_same_rows(plain.result.tape, static_cast<size_t>(state.step), forked.result.tape,
                     c.name + ", continued from step " + std::to_string(state.step));
  }
}

const std::vector<std::string> kShort = {"duration=3", "disturbances[0].windows=[[0.5, 1.2], [2.0, 2.6]]"};

std::vector<std::string> with(std::vector<std::string> overrides, const std::vector<std::string>& more) {
  overrides.insert(overrides.end(), more.begin(), more.end());
  return overrides;
}

const std::string kFriction = "model_overrides.joints.cart_slide.friction=0.4";
const std::string kDamping = "model_overrides.joints.cart_slide.damping=0.5";
const std::string kPoleFriction = "model_overrides.joints.pole_hinge.friction=0.002";

INSTANTIATE_TEST_SUITE_P(
    EnginesControllersSensors, RunStateFork,
    ::testing::Values(
        // The lab: noise, delay, quantization, finite differences, saturation, rate limit, φ.
        Case{"lab_bullet_rk4", "scenarios/lab.yaml", kShort},
        Case{"lab_bullet_semi_implicit", "scenarios/lab.yaml", with(kShort, {"plant.integrator=semi_implicit"})},
        Case{"lab_analytic", "scenarios/lab.yaml", with(kShort, {"plant.engine=analytic"})},
        Case{"lab_500hz", "scenarios/lab.yaml", with(kShort, {"controller.rate_hz=500"})},
        // Stick-slip and damping, on both engines and both integrators.
        Case{"friction_bullet_rk4", "scenarios/lab.yaml", with(kShort, {kFriction, kDamping, kPoleFriction})},
        Case{"friction_bullet_semi_implicit", "scenarios/lab.yaml",
             with(kShort, {kFriction, kDamping, kPoleFriction, "plant.integrator=semi_implicit"})},
        Case{"friction_analytic", "scenarios/lab.yaml",
             with(kShort, {kFriction, kDamping, kPoleFriction, "plant.engine=analytic"})},
        // Every built-in controller.
        Case{"lqr_noisy", "scenarios/lqr_balance.yaml",
             {"duration=3", "sensors.theta.noise_std=0.001", "sensors.x.delay=0.003", "actuator.rate_limit=500"}},
        Case{"lqr_discrete_analytic", "scenarios/lqr_balance.yaml",
             {"duration=3", "plant.engine=analytic", "controller.design=discrete", "sensors.theta.noise_std=0.001"}},
        Case{"pd", "scenarios/lqr_balance.yaml",
             {"duration=3", "controller={type: pd, rate_hz: 1000, kp_theta: 60, kd_theta: 6, kp_x: 1, kd_x: 2}",
              "sensors.theta.noise_std=0.001"}},
        Case{"none", "scenarios/lqr_balance.yaml",
             {"duration=3", "initial_state.theta=1e-6", "controller={type: none, rate_hz: 1000}",
              "sensors.theta.noise_std=0.001"}},
        // PCT-RBFN with its outer loop on the finite track.
        Case{"track_outer_loop", "scenarios/track_case2.yaml", {"duration=3", "sensors.x.noise_std=0.0005"}},
        // A pole that hangs at q = 0: upright is q = π (θ does not round-trip through q bit for bit).
        Case{"upright_at_pi", "scenarios/lqr_balance.yaml",
             {"duration=3", "model=../tests/data/urdf/accepted/hanging_at_joint_zero.urdf",
              "initial_state.theta=0.05"}}),
    [](const ::testing::TestParamInfo<Case>& param) { return param.param.name; });

TEST(RunStateFork, RefusesAStateThatDoesNotFitTheRun) {
  std::vector<RunState> states;
  RunStateOptions capture;
  capture.capture = StateCapture{{500}, [&](const RunState& s) { states.push_back(s); }};
  run_scenario(load_scenario("scenarios/lqr_balance.yaml", {"duration=1"}), nullptr, capture);
  ASSERT_EQ(states.size(), 1u);
  auto refusal = [&](const std::vector<std::string>& overrides) -> std::string {
    RunStateOptions from;
    from.from = &states[0];
    try {
      run_scenario(load_scenario("scenarios/lqr_balance.yaml", overrides), nullptr, from);
    } catch (const Error& e) {
      return e.what();
    }
    return "(accepted)";
  };
  auto expect_refusal = [&](const std::vector<std::string>& overrides, const std::string& part) {
    const std::string message = refusal(overrides);
    EXPECT_NE(message.find(part), std::string::npos) << message;
  };
  expect_refusal({"duration=1", "plant.dt=0.0005"}, "physics step of 0.001 s, this run steps 5e-04 s");
  expect_refusal({"duration=0.4"}, "t = 0.5 s (step 500), outside this run of 0.4 s");
  expect_refusal({"duration=1", "plant.engine=analytic"}, "saved from the 'bullet' engine, this plant is 'analytic'");
  expect_refusal({"duration=1", "controller={type: pd, rate_hz: 1000}"},
                 "saved from a 'lqr' controller, this one is 'pd'");
  expect_refusal({"duration=1", "sensors.theta.delay=0.6"}, "this run's sensor delay needs 500");
  // Other gains, noise or forces fit: a fork.
  EXPECT_EQ(refusal({"duration=1", "controller.q_theta=200", "sensors.theta.noise_std=0.01"}), "(accepted)");
}

}  // namespace
}  // namespace cartpole
