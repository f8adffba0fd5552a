#include "python/src/stepwise_simulation.h"

#include <cmath>

#include "cartpole/controllers/config_field.h"
#include "cartpole/core/error.h"

namespace cartpole {

// The controller a stepped run's loop is built with: it is never asked for an update (the loop's
// pauses are answered from outside); it has no channels and an empty snapshot.
class ExternalForceController final : public Controller {
 public:
  std::string type() const override { return "external"; }
  void reset() override {}
  double update(const SensedState&) override { throw ControllerError("a stepped run's force comes from step()"); }
  const std::vector<std::string>& channel_names() const override { return no_channels_; }
  std::vector<double> channel_values() const override { return {}; }
  std::optional<ControllerSnapshot> snapshot() const override { return ControllerSnapshot{type(), {}}; }
  void restore(const ControllerSnapshot& snapshot) override { check_snapshot_shape(snapshot, type(), 0); }

 private:
  std::vector<std::string> no_channels_;
};

StepwiseSimulation::StepwiseSimulation(CompiledScenario scenario, std::uint64_t seed)
    : scenario_(std::move(scenario)), seed_(seed) {
  const Scenario& s = scenario_.scenario();
  PlantSettings settings;
  settings.dt = s.dt;
  settings.gravity_W = Eigen::Vector3d(0.0, 0.0, -s.gravity);
  plant_ = s.plant->make(s.model, settings);
  actuator_ = std::make_unique<Actuator>(s.actuator);
  disturbances_ = std::make_unique<Disturbances>(s.disturbances, s.model, settings.gravity_W);
  controller_ = std::make_unique<ExternalForceController>();
  config_.duration = s.duration;
  config_.control_steps = s.control_steps;
  config_.fall_angle = s.fall_angle;
  config_.track_margin = s.track_margin;
  config_.track_lower = s.model.track_lower();
  config_.track_upper = s.model.track_upper();
  // The tape is only the loop's scratch here: a few rows, cleared as they fill (memory stays flat
  // over an episode of any length).
  config_.chunk_rows = 64;
  reset(seed);
}

StepwiseSimulation::~StepwiseSimulation() = default;

void StepwiseSimulation::reset(std::optional<std::uint64_t> seed) {
  if (seed) seed_ = *seed;
  loop_.reset();  // it refers to the sensors replaced here
  const Scenario& s = scenario_.scenario();
  sensors_ = std::make_unique<Sensors>(s.sensors, s.dt, seed_);
  // As Simulator::run starts a run.
  actuator_->reset();
  plant_->set_state(s.initial_state);
  RunState start;
  start.dt = plant_->dt();
  start.control_steps = config_.control_steps;
  start.disturbance_values.assign(disturbances_->column_names().size(), 0.0);
  loop_ = std::make_unique<RunLoop>(*plant_, *sensors_, *controller_, *actuator_, *disturbances_, config_, no_capture_,
                                    std::move(start));
  status_ = "running";
  message_.clear();
  advance();  // to the first update, which reads the sensors at t = 0
}

void StepwiseSimulation::step(double force) {
  if (!running()) {
    throw Error("step(): the run ended (" + status_ + " at t = " + format_real(time_) + " s" +
                (message_.empty() ? "" : ": " + message_) + "); call reset() or restore() first");
  }
  if (!std::isfinite(force)) throw Error("step(force): the force must be finite, got " + format_real(force) + " N");
  loop_->answer(force, {});
  advance();
}

void StepwiseSimulation::advance() {
  const bool paused = loop_->advance();
  true_state_ = plant_->state();
  // What the actuator applied over the last physics step (the tape row before the pause's).
  applied_force_ = actuator_->applied();
  sensed_ = loop_->sensed();
  disturbance_values_ = loop_->state().disturbance_values;
  if (paused) {
    time_ = static_cast<double>(loop_->step()) * plant_->dt();
  } else {
    const RunResult& result = loop_->result();
    time_ = result.t_end;
    status_ = to_string(result.status);
    message_ = result.message;
  }
}

StepwiseSimulation::Snapshot StepwiseSimulation::snapshot() const {
  return Snapshot{running() ? loop_->paused_state() : RunState{}, disturbance_values_, sensed_, true_state_, time_, applied_force_, status_,
                  message_, &scenario_.scenario(), scenario_};
}

void StepwiseSimulation::restore(const Snapshot& snapshot) {
  if (snapshot.scenario != &scenario_.scenario()) {
    throw Error("restore(): the snapshot is of a simulation of another scenario ('" + (snapshot.scenario ? snapshot.scenario->name : std::string()) + "'" +
                "); a snapshot restores into a Simulation of the same compiled scenario");
  }
  if (snapshot.status == "running") {
    const RunState& state = snapshot.state;
    plant_->restore(state.plant);
    sensors_->restore(state.sensors);
    actuator_->restore(state.actuator);
    loop_ = std::make_unique<RunLoop>(RunLoop::Paused{}, *plant_, *sensors_, *controller_, *actuator_, *disturbances_,
                                      config_, no_capture_, state);
  }
  disturbance_values_ = snapshot.disturbance_values;
  sensed_ = snapshot.sensed;
  true_state_ = snapshot.true_state;
  time_ = snapshot.time;
  applied_force_ = snapshot.applied_force;
  status_ = snapshot.status;
  message_ = snapshot.message;
}

}  // namespace cartpole
