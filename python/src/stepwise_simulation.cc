#include "python/src/stepwise_simulation.h"

#include <cmath>

#include "cartpole/controllers/config_field.h"
#include "cartpole/core/error.h"

namespace cartpole {

// Reached the next control instant: the simulator's own stop for a controller fault, taken as
// "pause here" (the run state of this step was captured before).
class StepBoundary : public ControllerFault {
 public:
  using ControllerFault::ControllerFault;
};

// The controller of a stepped run: returns the caller's force at the first update, records the
// sensed state of the second and stops the run there.
class ExternalForceController final : public Controller {
 public:
  std::string type() const override { return "external"; }
  void reset() override {}  // run_from() calls it; the step's plan (prepare) must survive it
  void prepare(std::optional<double> force) {
    force_ = force;
    reached_ = false;
  }
  double update(const SensedState& sensed) override {
    if (force_) {
      const double force = *force_;
      force_.reset();
      return force;
    }
    next_ = sensed;
    reached_ = true;
    throw StepBoundary("paused at the next control instant");
  }
  const std::vector<std::string>& channel_names() const override { return no_channels_; }
  std::vector<double> channel_values() const override { return {}; }
  std::optional<ControllerSnapshot> snapshot() const override { return ControllerSnapshot{type(), {}}; }
  void restore(const ControllerSnapshot& snapshot) override { check_snapshot_shape(snapshot, type(), 0); }

  bool reached() const { return reached_; }
  const SensedState& next() const { return next_; }

 private:
  std::optional<double> force_;
  bool reached_ = false;
  SensedState next_;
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
  reset(seed);
}

StepwiseSimulation::~StepwiseSimulation() = default;

void StepwiseSimulation::build_simulator(long long end_step) {
  const Scenario& s = scenario_.scenario();
  SimulationConfig config;
  // The run's own end, or just past the next control instant: the loop reserves its tape up to the
  // end, and a step needs a few rows, not the rest of the run's.
  const long long last = std::llround(s.duration / s.dt);
  config.duration = end_step < last ? static_cast<double>(end_step) * s.dt : s.duration;
  config.control_steps = s.control_steps;
  config.fall_angle = s.fall_angle;
  config.track_margin = s.track_margin;
  config.track_lower = s.model.track_lower();
  config.track_upper = s.model.track_upper();
  simulator_ = std::make_unique<Simulator>(*plant_, *sensors_, *controller_, *actuator_, *disturbances_, config);
}

void StepwiseSimulation::reset(std::optional<std::uint64_t> seed) {
  if (seed) seed_ = *seed;
  sensors_ = std::make_unique<Sensors>(scenario_.scenario().sensors, scenario_.scenario().dt, seed_);
  build_simulator(1);
  status_ = "running";
  message_.clear();
  // The run from the initial state up to its first update, which reads the sensors at t = 0.
  std::optional<RunState> start;
  simulator_->capture_states({{0}, [&](const RunState& s) { start = s; }});
  controller_->prepare(std::nullopt);
  const RunResult result = simulator_->run(scenario_.scenario().initial_state);
  if (!start) throw Error(scenario_.scenario().file + ": the run ended before its first step: " + result.message);
  state_ = *start;
  time_ = 0.0;
  true_state_ = result.tape.true_state.back();
  applied_force_ = 0.0;
  if (controller_->reached()) {
    sensed_ = controller_->next();
  } else {
    sensed_ = result.tape.sensed.back();
    status_ = to_string(result.status);
    message_ = result.message;
  }
}

void StepwiseSimulation::step(double force) {
  if (!running()) {
    throw Error("step(): the run ended (" + status_ + " at t = " + format_real(time_) + " s" +
                (message_.empty() ? "" : ": " + message_) + "); call reset() or restore() first");
  }
  if (!std::isfinite(force)) throw Error("step(force): the force must be finite, got " + format_real(force) + " N");
  advance(force);
}

void StepwiseSimulation::advance(std::optional<double> force) {
  const long long next_step = state_.step + scenario_.scenario().control_steps;
  build_simulator(next_step + 1);
  std::optional<RunState> next;
  simulator_->capture_states({{next_step}, [&](const RunState& s) { next = s; }});
  controller_->prepare(force);
  const RunResult result = simulator_->run_from(state_);
  const Tape& tape = result.tape;
  true_state_ = tape.true_state.back();
  // The last row is the state at the stop, its inputs repeated: the row before holds what was applied.
  applied_force_ = tape.rows() >= 2 ? tape.force_applied[tape.rows() - 2] : tape.force_applied.back();
  if (next) state_ = *next;
  time_ = result.t_end;
  if (controller_->reached()) {
    sensed_ = controller_->next();
  } else {
    status_ = to_string(result.status);
    message_ = result.message;
  }
}

StepwiseSimulation::Snapshot StepwiseSimulation::snapshot() const {
  return Snapshot{state_, sensed_, true_state_, time_, applied_force_, status_, message_, &scenario_.scenario(), scenario_};
}

void StepwiseSimulation::restore(const Snapshot& snapshot) {
  if (snapshot.scenario != &scenario_.scenario()) {
    throw Error("restore(): the snapshot is of a simulation of another scenario ('" + (snapshot.scenario ? snapshot.scenario->name : std::string()) + "'" +
                "); a snapshot restores into a Simulation of the same compiled scenario");
  }
  state_ = snapshot.state;
  sensed_ = snapshot.sensed;
  true_state_ = snapshot.true_state;
  time_ = snapshot.time;
  applied_force_ = snapshot.applied_force;
  status_ = snapshot.status;
  message_ = snapshot.message;
}

}  // namespace cartpole
