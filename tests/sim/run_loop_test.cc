// RunLoop (src/sim/run_loop.h): the simulator's loop paused at each control update. Answered from
// outside it is the run Simulator gives with the same law inside; a paused state continues on
// other parts bit for bit; a failed update ends the run where it paused.
#include "src/sim/run_loop.h"

#include <gtest/gtest.h>

#include <cstring>

#include "cartpole/model/urdf_loader.h"
#include "src/plant/analytic_plant.h"

namespace cartpole {
namespace {

double pd(const SensedState& s) { return 20.0 * s.theta + 3.0 * s.theta_dot + 0.5 * s.x + 1.0 * s.x_dot; }

// The same law as a Controller (for Simulator), with one channel and a snapshot.
class PdLaw final : public Controller {
 public:
  std::string type() const override { return "pd_law"; }
  void reset() override {}
  double update(const SensedState& sensed) override { return last_ = pd(sensed); }
  const std::vector<std::string>& channel_names() const override { return names_; }
  std::vector<double> channel_values() const override { return {last_}; }
  std::optional<ControllerSnapshot> snapshot() const override { return ControllerSnapshot{type(), {}}; }
  void restore(const ControllerSnapshot&) override {}

 private:
  double last_ = 0.0;
  std::vector<std::string> names_{"force"};
};

SensorsConfig noisy() {
  SensorsConfig c;
  c.theta.noise_std = 0.002;
  c.x.noise_std = 0.001;
  c.theta_dot.delay = 0.002;
  return c;
}

struct Rig {
  ModelDescription model = load_model("models/cartpole.urdf");
  AnalyticPlant plant{model, AnalyticPlantConfig{}};
  Sensors sensors{noisy(), 1e-3, 5};
  Actuator actuator{ActuatorConfig{}};
  Disturbances disturbances{{}, model, Eigen::Vector3d(0, 0, -9.8)};
  PdLaw controller;
  SimulationConfig config;
  StateCapture no_capture;
  Rig() {
    config.duration = 0.5;
    config.control_steps = 2;
    plant.set_state(JointState{0.0, 0.0, 0.1, 0.0});
  }
  RunState start() const {
    RunState s;
    s.dt = plant.dt();
    s.control_steps = config.control_steps;
    s.channels.assign(1, 0.0);
    return s;
  }
};

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(RunLoop, AnsweredFromOutsideItIsTheSimulatorsRun) {
  Rig inside, outside;
  Simulator simulator(inside.plant, inside.sensors, inside.controller, inside.actuator, inside.disturbances,
                      inside.config);
  const RunResult expected = simulator.run(JointState{0.0, 0.0, 0.1, 0.0});
  RunLoop loop(outside.plant, outside.sensors, outside.controller, outside.actuator, outside.disturbances,
               outside.config, outside.no_capture, outside.start());
  int pauses = 0;
  while (loop.advance()) {
    const double force = pd(loop.sensed());
    loop.answer(force, {force});
    ++pauses;
  }
  const RunResult got = loop.take_result();
  EXPECT_EQ(pauses, 250);  // 0.5 s at 500 Hz; none at the last step, where the run completes
  ASSERT_EQ(got.status, expected.status);
  ASSERT_EQ(got.tape.rows(), expected.tape.rows());
  for (size_t i = 0; i < got.tape.rows(); ++i) {
    ASSERT_TRUE(same_bits(got.tape.true_state[i].theta, expected.tape.true_state[i].theta)) << "row " << i;
    ASSERT_TRUE(same_bits(got.tape.sensed[i].theta, expected.tape.sensed[i].theta)) << "row " << i;
    ASSERT_TRUE(same_bits(got.tape.force_command[i], expected.tape.force_command[i])) << "row " << i;
    ASSERT_TRUE(same_bits(got.tape.controller_values[i], expected.tape.controller_values[i])) << "row " << i;
  }
}

TEST(RunLoop, APausedStateContinuesOnOtherPartsBitForBit) {
  Rig first, second;
  RunLoop loop(first.plant, first.sensors, first.controller, first.actuator, first.disturbances, first.config,
               first.no_capture, first.start());
  for (int k = 0; k < 40; ++k) {
    ASSERT_TRUE(loop.advance());
    loop.answer(pd(loop.sensed()), {0.0});
  }
  ASSERT_TRUE(loop.advance());
  const RunState paused = loop.paused_state();
  second.plant.restore(paused.plant);
  second.sensors.restore(paused.sensors);
  second.actuator.restore(paused.actuator);
  RunLoop resumed(RunLoop::Paused{}, second.plant, second.sensors, second.controller, second.actuator,
                  second.disturbances, second.config, second.no_capture, paused);
  EXPECT_EQ(resumed.step(), loop.step());
  for (int k = 0; k < 60; ++k) {
    ASSERT_TRUE(same_bits(resumed.sensed().theta, loop.sensed().theta)) << "pause " << k;
    ASSERT_TRUE(same_bits(resumed.sensed().x, loop.sensed().x)) << "pause " << k;
    const double force = pd(loop.sensed());
    loop.answer(force, {0.0});
    resumed.answer(force, {0.0});
    ASSERT_TRUE(loop.advance());
    ASSERT_TRUE(resumed.advance());
    ASSERT_TRUE(same_bits(second.plant.state().theta, first.plant.state().theta)) << "pause " << k;
  }
}

TEST(RunLoop, AFailedUpdateEndsTheRunWhereItPaused) {
  Rig rig;
  RunLoop loop(rig.plant, rig.sensors, rig.controller, rig.actuator, rig.disturbances, rig.config, rig.no_capture,
               rig.start());
  for (int k = 0; k < 3; ++k) {
    ASSERT_TRUE(loop.advance());
    loop.answer(0.0, {0.0});
  }
  ASSERT_TRUE(loop.advance());
  loop.fail(RunStatus::error, "the controller raised");
  EXPECT_TRUE(loop.ended());
  EXPECT_FALSE(loop.advance());
  const RunResult result = loop.take_result();
  EXPECT_EQ(result.status, RunStatus::error);
  EXPECT_EQ(result.message, "the controller raised");
  EXPECT_DOUBLE_EQ(result.t_end, 0.006);  // the 4th update, at step 6
  EXPECT_EQ(result.tape.rows(), 7u);       // steps 0-5 and the row at the stop
}

TEST(RunLoop, APausedStateNeedsAControllerThatSnapshots) {
  Rig rig;
  class NoSnapshot final : public Controller {
   public:
    std::string type() const override { return "no_snapshot"; }
    void reset() override {}
    double update(const SensedState&) override { return 0.0; }
    const std::vector<std::string>& channel_names() const override { return names_; }
    std::vector<double> channel_values() const override { return {}; }

   private:
    std::vector<std::string> names_;
  } controller;
  RunState start = rig.start();
  start.channels.clear();
  RunLoop loop(rig.plant, rig.sensors, controller, rig.actuator, rig.disturbances, rig.config, rig.no_capture, start);
  ASSERT_TRUE(loop.advance());
  try {
    (void)loop.paused_state();
    ADD_FAILURE() << "no error";
  } catch (const Error& error) {
    EXPECT_STREQ(error.what(), "controller 'no_snapshot' cannot save its state (it keeps no snapshot)");
  }
}

}  // namespace
}  // namespace cartpole
