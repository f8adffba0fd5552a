// A scenario stepped from outside, one control period per step(force): what cartpole.Simulation
// and the Gymnasium-style environments drive. There is no second simulation loop: the episode is
// one RunLoop (src/sim/run_loop.h, the simulator's own loop), kept live across steps, paused at
// each control update once the sensors have been read there and answered with the caller's force.
// So a stepped run is the simulator's own run, bit for bit, a step costs its physics steps (no
// snapshot or restore), and a snapshot is the paused loop's whole state (exact: the parts restore
// exactly and the loop resumes at the same pause).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "cartpole/plant/plant.h"
#include "cartpole/scenario/compiled_scenario.h"
#include "cartpole/sim/run_state.h"
#include "src/sim/simulator.h"
#include "src/scenario/scenario.h"
#include "src/sim/run_loop.h"

namespace cartpole {

class ExternalForceController;

class StepwiseSimulation {
 public:
  // Everything the scenario names, with the sensors' noise seeded by `seed`; then reset().
  StepwiseSimulation(CompiledScenario scenario, std::uint64_t seed);
  ~StepwiseSimulation();
  StepwiseSimulation(const StepwiseSimulation&) = delete;
  StepwiseSimulation& operator=(const StepwiseSimulation&) = delete;

  // Back to the scenario's initial state at t = 0 (sensors re-seeded, with `seed` when given).
  void reset(std::optional<std::uint64_t> seed = std::nullopt);
  // Holds `force` [N] (before the actuator's limits) for one control period. Throws
  // cartpole::Error for a non-finite force or when the run has ended (status() != "running").
  void step(double force);

  // What a controller is given at time(): the sensors' reading there. After the run ended at a
  // fall, a track limit or the scenario's end, where the simulator reads no sensors, the last one.
  const SensedState& sensed() const { return sensed_; }
  const JointState& true_state() const { return true_state_; }
  double time() const { return time_; }
  // "running", or the run's end: "completed" (the scenario's duration), "fell", "track_limit",
  // "diverged"; message() says why.
  const std::string& status() const { return status_; }
  const std::string& message() const { return message_; }
  bool running() const { return status_ == "running"; }
  // N: what the actuator applied over the last physics step (after saturation and rate limit).
  double applied_force() const { return applied_force_; }
  // Each disturbance's magnitude over the last physics step, in its telemetry unit (0 = off).
  const std::vector<double>& disturbance_values() const { return disturbance_values_; }
  std::uint64_t seed() const { return seed_; }
  const Scenario& scenario() const { return scenario_.scenario(); }

  struct Snapshot {
    RunState state;  // the paused loop's (RunLoop::paused_state); unused once the run ended
    std::vector<double> disturbance_values;
    SensedState sensed;
    JointState true_state;
    double time = 0.0;
    double applied_force = 0.0;
    std::string status;
    std::string message;
    const Scenario* scenario = nullptr;  // restore() checks it is the simulation's (shared by copies)
    std::optional<CompiledScenario> compiled;  // keeps it alive
  };
  Snapshot snapshot() const;
  // Exact: every later step is bit-identical to the steps after snapshot(). Throws cartpole::Error
  // for a snapshot of a simulation of another scenario.
  void restore(const Snapshot& snapshot);

 private:
  // Runs the loop to its next pause (or the run's end) and takes what a caller sees there.
  void advance();

  CompiledScenario scenario_;
  std::uint64_t seed_;
  std::unique_ptr<Plant> plant_;
  std::unique_ptr<Sensors> sensors_;
  std::unique_ptr<Actuator> actuator_;
  std::unique_ptr<Disturbances> disturbances_;
  std::unique_ptr<ExternalForceController> controller_;
  SimulationConfig config_;
  StateCapture no_capture_;
  std::unique_ptr<RunLoop> loop_;  // paused at time_'s control update while running()
  SensedState sensed_;
  JointState true_state_;
  std::vector<double> disturbance_values_;
  double time_ = 0.0;
  double applied_force_ = 0.0;
  std::string status_ = "running";
  std::string message_;
};

}  // namespace cartpole
