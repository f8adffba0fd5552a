// n stepped runs of one compiled scenario, stepped together by one call: the core of
// cartpole.gym.VectorEnv. Each environment is a StepwiseSimulation of its own (its own plant,
// sensors and seed), so environment i is exactly a CartPoleEnv seeded as it is. Python passes the
// forces and which environments to reset first (next-step autoreset, decided in cartpole/gym.py);
// step() runs without the GIL and fills caller-owned arrays.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "python/src/stepwise_simulation.h"

namespace cartpole {

// What VectorEnv reports per environment (the status as a code: names in kStatusNames).
enum class StepStatus : std::int8_t { running = 0, completed = 1, fell = 2, track_limit = 3, diverged = 4, other = 5 };
inline constexpr const char* kStatusNames[] = {"running", "completed", "fell", "track_limit", "diverged", "other"};

// Arrays of n rows the step fills (row-major; observation and true_state have 4 columns).
struct VectorStepOutput {
  double* observation;
  double* true_state;
  double* time;
  double* force_requested;
  double* force;  // after the clip to the force limit
  double* force_applied;
  std::int8_t* status;
};

class VectorSimulation {
 public:
  // Throws cartpole::Error for n < 1.
  VectorSimulation(const CompiledScenario& scenario, long long n);

  size_t size() const { return simulations_.size(); }
  // Every environment back to t = 0, environment i with seeds[i] (size() of them).
  void reset(const std::vector<std::uint64_t>& seeds, const VectorStepOutput& out);
  // One control period for each environment: those with reset[i] are reset with seeds[i] instead
  // (their force ignored, their row the new episode's first), the others hold forces[i] clipped to
  // ±force_limit. Throws cartpole::Error, before any environment moves, for a non-finite force or an
  // environment that ended and is not reset.
  void step(const double* forces, const std::uint8_t* reset, const std::uint64_t* seeds, double force_limit,
            const VectorStepOutput& out);

  const StepwiseSimulation& simulation(size_t i) const { return *simulations_[i]; }

 private:
  void report(size_t i, const VectorStepOutput& out) const;

  std::vector<std::unique_ptr<StepwiseSimulation>> simulations_;
};

StepStatus step_status(const std::string& status);

}  // namespace cartpole
