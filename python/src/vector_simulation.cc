#include "python/src/vector_simulation.h"

#include <algorithm>
#include <cmath>

#include "cartpole/core/error.h"
#include "src/core/number_format.h"

namespace cartpole {

StepStatus step_status(const std::string& status) {
  for (int code = 0; code < 5; ++code) {
    if (status == kStatusNames[code]) return static_cast<StepStatus>(code);
  }
  return StepStatus::other;
}

VectorSimulation::VectorSimulation(const CompiledScenario& scenario, long long n) {
  if (n < 1) throw Error("VectorEnv: n must be at least 1, got " + std::to_string(n));
  simulations_.reserve(static_cast<size_t>(n));
  for (long long i = 0; i < n; ++i) {
    simulations_.push_back(std::make_unique<StepwiseSimulation>(scenario, scenario->seed + static_cast<std::uint64_t>(i)));
  }
}

void VectorSimulation::report(size_t i, const VectorStepOutput& out) const {
  const StepwiseSimulation& sim = *simulations_[i];
  const SensedState& s = sim.sensed();
  double* observation = out.observation + 4 * i;
  observation[0] = s.x;
  observation[1] = s.x_dot;
  observation[2] = s.theta;
  observation[3] = s.theta_dot;
  const JointState& q = sim.true_state();
  double* true_state = out.true_state + 4 * i;
  true_state[0] = q.x;
  true_state[1] = q.x_dot;
  true_state[2] = q.theta;
  true_state[3] = q.theta_dot;
  out.time[i] = sim.time();
  out.force_applied[i] = sim.applied_force();
  out.status[i] = static_cast<std::int8_t>(step_status(sim.status()));
}

void VectorSimulation::reset(const std::vector<std::uint64_t>& seeds, const VectorStepOutput& out) {
  for (size_t i = 0; i < simulations_.size(); ++i) {
    simulations_[i]->reset(seeds[i]);
    out.force_requested[i] = 0.0;
    out.force[i] = 0.0;
    report(i, out);
  }
}

void VectorSimulation::step(const double* forces, const std::uint8_t* reset, const std::uint64_t* seeds,
                            double force_limit, const VectorStepOutput& out) {
  for (size_t i = 0; i < simulations_.size(); ++i) {
    if (reset[i]) continue;
    if (!std::isfinite(forces[i])) {
      throw Error("VectorEnv.step: environment " + std::to_string(i) + ": the force must be finite, got " +
                  format_real(forces[i]) + " N");
    }
    if (!simulations_[i]->running()) {
      throw Error("VectorEnv.step: environment " + std::to_string(i) + " ended (" + simulations_[i]->status() +
                  ") and is not being reset");
    }
  }
  for (size_t i = 0; i < simulations_.size(); ++i) {
    StepwiseSimulation& sim = *simulations_[i];
    if (reset[i]) {
      sim.reset(seeds[i]);
      out.force_requested[i] = 0.0;
      out.force[i] = 0.0;
    } else {
      const double force = std::clamp(forces[i], -force_limit, force_limit);
      sim.step(force);
      out.force_requested[i] = forces[i];
      out.force[i] = force;
    }
    report(i, out);
  }
}

}  // namespace cartpole
