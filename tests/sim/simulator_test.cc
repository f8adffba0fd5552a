#include "src/sim/simulator.h"

#include "controllers/baselines/zero_force_controller.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "cartpole/model/urdf_loader.h"
#include "src/plant/analytic_plant.h"

namespace cartpole {
namespace {

// Returns a fixed force and counts its updates; records the sensed times.
class ConstantForce final : public Controller {
 public:
  explicit ConstantForce(double force) : force_(force) {}
  std::string type() const override { return "constant"; }
  void reset() override { times.clear(); }
  double update(const SensedState& sensed) override {
    times.push_back(sensed.t);
    return force_;
  }
  const std::vector<std::string>& channel_names() const override { return names_; }
  std::vector<double> channel_values() const override { return {static_cast<double>(times.size())}; }
  std::vector<double> times;

 private:
  double force_;
  std::vector<std::string> names_{"updates"};
};

class NonFinite final : public Controller {
 public:
  std::string type() const override { return "faulty"; }
  void reset() override {}
  double update(const SensedState& s) override {
    if (s.t > 0.05) throw ControllerFault("faulty: u is not finite at t = " + std::to_string(s.t));
    return 0.0;
  }
  const std::vector<std::string>& channel_names() const override { return names_; }
  std::vector<double> channel_values() const override { return {}; }

 private:
  std::vector<std::string> names_;
};

// Its own code fails (as a Python controller's exception is reported): ControllerError.
class FailsItself final : public Controller {
 public:
  std::string type() const override { return "fails_itself"; }
  void reset() override {}
  double update(const SensedState& s) override {
    if (s.t >= 0.02) throw ControllerError("fails_itself at t = 0.02 s: update() raised an exception");
    return 0.0;
  }
  const std::vector<std::string>& channel_names() const override { return names_; }
  std::vector<double> channel_values() const override { return {}; }

 private:
  std::vector<std::string> names_;
};

struct Rig {
  ModelDescription model = load_model("models/cartpole.urdf");
  AnalyticPlant plant{model, AnalyticPlantConfig{}};
  Sensors sensors{SensorsConfig{}, 1e-3, 1};
  Actuator actuator{ActuatorConfig{}};
  Disturbances disturbances{{}, model, Eigen::Vector3d(0, 0, -9.8)};
};

TEST(Simulator, ControllerRunsEveryControlPeriodWithZeroOrderHold) {
  Rig rig;
  ConstantForce controller(0.5);
  SimulationConfig config;
  config.duration = 0.1;
  config.control_steps = 4;
  Simulator sim(rig.plant, rig.sensors, controller, rig.actuator, rig.disturbances, config);
  const RunResult r = sim.run({0, 0, 0.01, 0});
  EXPECT_EQ(r.status, RunStatus::completed);
  EXPECT_DOUBLE_EQ(r.t_end, 0.1);
  EXPECT_EQ(r.tape.rows(), 101u);  // 100 steps + the final state
  ASSERT_EQ(controller.times.size(), 25u);
  EXPECT_DOUBLE_EQ(controller.times[1], 0.004);
  for (size_t k = 0; k + 1 < r.tape.rows(); ++k) EXPECT_EQ(r.tape.force_applied[k], 0.5);
  EXPECT_EQ(r.tape.controller(5, 0), 2.0);  // channel held between updates
}

// Continued from a state between two updates (step 6 of a 4-step control period), the controller
// updates on the run's own grid (steps 8, 12, ...), as in the uninterrupted run.
TEST(Simulator, ContinuedBetweenUpdatesTheControllerKeepsTheRunsGrid) {
  class Clock final : public Controller {
   public:
    std::string type() const override { return "clock"; }
    void reset() override { times.clear(); }
    double update(const SensedState& sensed) override {
      times.push_back(sensed.t);
      return 0.1;
    }
    const std::vector<std::string>& channel_names() const override { return names_; }
    std::vector<double> channel_values() const override { return {}; }
    std::optional<ControllerSnapshot> snapshot() const override { return ControllerSnapshot{type(), {}}; }
    void restore(const ControllerSnapshot&) override {}
    std::vector<double> times;

   private:
    std::vector<std::string> names_;
  };
  Rig rig;
  Clock controller;
  SimulationConfig config;
  config.duration = 0.1;
  config.control_steps = 4;
  Simulator sim(rig.plant, rig.sensors, controller, rig.actuator, rig.disturbances, config);
  std::vector<RunState> captured;
  sim.capture_states({{6}, [&](const RunState& state) { captured.push_back(state); }});
  const RunResult whole = sim.run({0, 0, 0.01, 0});
  ASSERT_EQ(captured.size(), 1u);
  const std::vector<double> uninterrupted = controller.times;
  ASSERT_EQ(uninterrupted.size(), 25u);  // steps 0, 4, ..., 96
  const RunResult rest = sim.run_from(captured[0]);
  ASSERT_EQ(controller.times.size(), 23u);  // steps 8, ..., 96
  for (size_t i = 0; i < controller.times.size(); ++i) EXPECT_EQ(controller.times[i], uninterrupted[i + 2]);
  ASSERT_EQ(rest.tape.rows(), whole.tape.rows() - 6);
  for (size_t i = 0; i < rest.tape.rows(); ++i) EXPECT_EQ(rest.tape.true_state[i].theta, whole.tape.true_state[i + 6].theta);
}

TEST(Simulator, FellEndsTheRunAndKeepsTheTape) {
  Rig rig;
  SimulationConfig config;
  config.duration = 10.0;
  config.fall_angle = 0.5;
  ZeroForceController none;
  Simulator sim(rig.plant, rig.sensors, none, rig.actuator, rig.disturbances, config);
  const RunResult r = sim.run({0, 0, 0.1, 0});
  EXPECT_EQ(r.status, RunStatus::fell);
  EXPECT_LT(r.t_end, 2.0);
  EXPECT_GT(std::abs(r.tape.true_state.back().theta), 0.5);
  EXPECT_EQ(r.tape.rows(), r.tape.force_applied.size());
}

TEST(Simulator, ControllerFaultEndsAsDiverged) {
  Rig rig;
  NonFinite controller;
  SimulationConfig config;
  config.duration = 1.0;
  Simulator sim(rig.plant, rig.sensors, controller, rig.actuator, rig.disturbances, config);
  const RunResult r = sim.run({0, 0, 0.01, 0});
  EXPECT_EQ(r.status, RunStatus::diverged);
  EXPECT_NE(r.message.find("not finite"), std::string::npos);
  EXPECT_NEAR(r.t_end, 0.051, 1e-9);
}

TEST(Simulator, ControllerErrorEndsAsErrorWithItsMessage) {
  Rig rig;
  FailsItself controller;
  SimulationConfig config;
  config.duration = 1.0;
  Simulator sim(rig.plant, rig.sensors, controller, rig.actuator, rig.disturbances, config);
  const RunResult r = sim.run({0, 0, 0.01, 0});
  EXPECT_EQ(r.status, RunStatus::error);
  EXPECT_EQ(to_string(r.status), "error");
  EXPECT_EQ(r.message, "fails_itself at t = 0.02 s: update() raised an exception");
  EXPECT_NEAR(r.t_end, 0.02, 1e-12);
  EXPECT_EQ(r.tape.rows(), 21u);  // every step up to the failing update, which is recorded
}

// A sensed value that is not finite (a hand-built sensor beyond the ranges a scenario allows) ends
// the run `diverged` before any controller sees it, as a non-finite force does, naming the channel.
TEST(Simulator, ANonFiniteSensedValueEndsAsDivergedNamingTheChannel) {
  Rig rig;
  SensorsConfig absurd;
  absurd.theta.bias = 1e308;
  absurd.theta.noise_std = 1e308;  // bias + noise overflows to ±inf at the first sample that adds up
  absurd.theta.resolution = 0.0;
  Sensors sensors(absurd, 1e-3, 1);
  ConstantForce controller(0.0);
  SimulationConfig config;
  config.duration = 1.0;
  Simulator sim(rig.plant, sensors, controller, rig.actuator, rig.disturbances, config);
  const RunResult r = sim.run({0, 0, 0.01, 0});
  EXPECT_EQ(r.status, RunStatus::diverged);
  EXPECT_EQ(r.message.rfind("the sensed state became non-finite (sensors.theta reads ", 0), 0u) << r.message;
  EXPECT_NE(r.message.find("inf): no controller can act on it"), std::string::npos) << r.message;
  // The controller never saw it: every update it had came before the last row.
  ASSERT_FALSE(r.tape.sensed.empty());
  EXPECT_FALSE(std::isfinite(r.tape.sensed.back().theta));
  for (double t : controller.times) EXPECT_LT(t, r.t_end);
}

// The analytic plant with a velocity clamp, as an engine like Bullet has one.
class ClampedPlant final : public Plant {
 public:
  ClampedPlant(Plant& inner, double limit) : inner_(inner), limit_(limit) {}
  std::string name() const override { return inner_.name(); }
  double dt() const override { return inner_.dt(); }
  double time() const override { return inner_.time(); }
  void set_state(const JointState& state) override { inner_.set_state(state); }
  JointState state() const override { return inner_.state(); }
  void step(const PlantInput& input) override { inner_.step(input); }
  Eigen::Vector2d accelerations(const JointState& s, const PlantInput& i) override { return inner_.accelerations(s, i); }
  JointDynamicsForces joint_dynamics_forces() const override { return inner_.joint_dynamics_forces(); }
  Eigen::Matrix2d mass_matrix(const JointState& s) override { return inner_.mass_matrix(s); }
  Eigen::Isometry3d link_pose(int link) const override { return inner_.link_pose(link); }
  double total_energy() const override { return inner_.total_energy(); }
  double velocity_limit() const override { return limit_; }

 private:
  Plant& inner_;
  double limit_;
};

TEST(Simulator, ReachingTheEngineVelocityClampEndsAsDivergedNotCompleted) {
  Rig rig;
  ClampedPlant plant(rig.plant, 1.0);  // 1 m/s
  ConstantForce push(20.0);
  SimulationConfig config;
  config.duration = 1.0;
  Simulator sim(plant, rig.sensors, push, rig.actuator, rig.disturbances, config);
  const RunResult r = sim.run({0, 0, 0.0, 0});
  EXPECT_EQ(r.status, RunStatus::diverged);
  EXPECT_LT(r.t_end, 0.1);
  // The push spins the pole up first: its rate reaches the clamp before the cart's speed does.
  EXPECT_NE(r.message.find("the pole angular velocity reached the engine's velocity clamp (1)"), std::string::npos)
      << r.message;
  EXPECT_GE(std::abs(r.tape.true_state.back().theta_dot), 1.0);  // the tape ends at the state that hit it
  // Without a clamp the same run completes (the analytic plant has none).
  EXPECT_EQ(rig.plant.velocity_limit(), std::numeric_limits<double>::infinity());
}

TEST(Simulator, TrackLimitEndsTheRun) {
  Rig rig;
  ConstantForce push(5.0);
  SimulationConfig config;
  config.duration = 10.0;
  config.fall_angle = 10.0;
  config.track_upper = 0.5;
  Simulator sim(rig.plant, rig.sensors, push, rig.actuator, rig.disturbances, config);
  const RunResult r = sim.run({});
  EXPECT_EQ(r.status, RunStatus::track_limit);
  EXPECT_GE(r.tape.true_state.back().x, 0.5 - config.track_margin);
}

TEST(Simulator, InterruptEndsTheRun) {
  Rig rig;
  std::atomic<bool> interrupt{true};
  SimulationConfig config;
  ZeroForceController none;
  Simulator sim(rig.plant, rig.sensors, none, rig.actuator, rig.disturbances, config);
  const RunResult r = sim.run({}, &interrupt);
  EXPECT_EQ(r.status, RunStatus::interrupted);
  EXPECT_EQ(r.t_end, 0.0);
  EXPECT_EQ(r.tape.rows(), 1u);
}

}  // namespace
}  // namespace cartpole

namespace cartpole {
namespace {

// Every stateful part (controller, noisy sensors with delay, rate-limited actuator) is put back
// to its initial state by run(): the same objects run twice give the same tape, bit for bit.
TEST(Simulator, TwoRunsOnTheSameObjectsGiveIdenticalTapes) {
  const ModelDescription model = load_model("models/cartpole.urdf");
  AnalyticPlant plant(model, AnalyticPlantConfig{});
  SensorsConfig sensing;
  sensing.theta.noise_std = 1e-3;
  sensing.theta.delay = 2e-3;
  sensing.x.noise_std = 1e-3;
  Sensors sensors(sensing, 1e-3, 7);
  ActuatorConfig limits;
  limits.rate_limit = 500.0;
  Actuator actuator(limits);
  const Disturbances disturbances(
      {parse_disturbance("{kind: paper_phi, phi: 5, windows: [[0.2, 0.4]]}", "test", 1.0)}, model,
      Eigen::Vector3d(0, 0, -9.8));
  const std::unique_ptr<Controller> controller =
      controller_registry().get("pct_rbfn", "test").configure({}, ControllerContext{})->make();
  SimulationConfig config;
  config.duration = 1.0;
  Simulator sim(plant, sensors, *controller, actuator, disturbances, config);
  JointState initial;
  initial.theta = 0.1;
  const RunResult first = sim.run(initial);
  const RunResult second = sim.run(initial);
  ASSERT_EQ(first.tape.rows(), second.tape.rows());
  for (size_t k = 0; k < first.tape.rows(); ++k) {
    ASSERT_EQ(first.tape.true_state[k].theta, second.tape.true_state[k].theta) << k;
    ASSERT_EQ(first.tape.sensed[k].theta, second.tape.sensed[k].theta) << k;
    ASSERT_EQ(first.tape.force_applied[k], second.tape.force_applied[k]) << k;
  }
  EXPECT_EQ(first.tape.controller_values, second.tape.controller_values);
  EXPECT_EQ(first.tape.disturbance_values, second.tape.disturbance_values);
}

}  // namespace
}  // namespace cartpole
