// The actuator between the controller's command and the cart: F_applied follows the commanded
// force times `gain` (1: exact; a gain error, e.g. for the gain margins of `cartpole margins`),
// optionally rate-limited (|dF/dt| <= rate_limit) and saturated (|F| <= force_limit). The
// applied force is what the plant gets and what the tape records.
#pragma once

#include <limits>

namespace cartpole {

struct ActuatorConfig {
  double force_limit = std::numeric_limits<double>::infinity();  // N; inf = none
  double rate_limit = std::numeric_limits<double>::infinity();   // N/s; inf = none
  double gain = 1.0;  // applied = gain × commanded before the limits (at 1 the command unchanged)
};

// The actuator's state between two steps (part of a RunState).
struct ActuatorSnapshot {
  double applied = 0.0;  // N, the force over the last step (the rate limit starts from it)
  bool limiting = false;
};

class Actuator {
 public:
  explicit Actuator(const ActuatorConfig& config) : config_(config) {}
  // The force applied over the next physics step of length dt for a held command.
  double apply(double commanded, double dt);
  double applied() const { return applied_; }
  // Back to rest: no force applied, not limiting.
  void reset() {
    applied_ = 0.0;
    limiting_ = false;
  }
  // True when the last apply() changed gain × command (saturation or rate limit acted).
  bool limiting() const { return limiting_; }

  ActuatorSnapshot snapshot() const { return ActuatorSnapshot{applied_, limiting_}; }
  void restore(const ActuatorSnapshot& s) {
    applied_ = s.applied;
    limiting_ = s.limiting;
  }

 private:
  ActuatorConfig config_;
  double applied_ = 0.0;
  bool limiting_ = false;
};

}  // namespace cartpole
