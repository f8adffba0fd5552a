// The controller boundary. A controller sees only the SensedState the sensors report (never the
// plant), is updated once per control period and returns the cart force F in newtons along +x.
// The caller holds F constant until the next update (zero-order hold). Its internal signals are
// exposed as named channels for telemetry.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "cartpole/core/error.h"
#include "cartpole/core/signals.h"

namespace cartpole {

// Thrown by Controller::update when the controller cannot produce a valid force: a non-finite
// sensed value, a non-finite result, or (PCT-RBFN without its protection) a divisor of the wrong
// sign. The message names the controller, the quantity, its value and the time.
class ControllerFault : public Error {
 public:
  using Error::Error;
};

// Thrown by Controller::update when the controller's own code failed rather than its arithmetic:
// a Python controller that raised an exception or returned something other than a number. The
// run ends with status `error`; the message names the controller, the time and (Python) the
// traceback.
class ControllerError : public Error {
 public:
  using Error::Error;
};

// A controller's internal state as numbers (part of a RunState); their meaning is the
// controller's own.
struct ControllerSnapshot {
  std::string type;  // Controller::type() of the controller it was taken from
  std::vector<double> values;
};

class Controller {
 public:
  virtual ~Controller() = default;

  // "pct_rbfn", "lqr", "pd": the name a scenario selects the controller by.
  virtual std::string type() const = 0;
  // Restores the initial internal state from the configuration (integrators, adaptive weights).
  virtual void reset() = 0;
  // One control period: consumes the sensed state at time sensed.t, returns F [N] along +x.
  // Never returns a non-finite value: throws ControllerFault instead.
  virtual double update(const SensedState& sensed) = 0;

  // Telemetry: names (snake_case ASCII, fixed for the controller's lifetime) and the values of
  // the most recent update, in the same order. Before the first update the values are zero.
  virtual const std::vector<std::string>& channel_names() const = 0;
  virtual std::vector<double> channel_values() const = 0;
  // The same values into `out`: the simulator calls this every control period, and an override
  // that assigns in place (out keeps its capacity between calls) allocates nothing there.
  virtual void write_channel_values(std::vector<double>& out) const { out = channel_values(); }

  // Snapshots (RunState): the internal state after the most recent update, such that restore()
  // of it on a controller of the same type and configuration makes every later update and channel
  // value bit-identical. A controller that cannot keeps the defaults: nullopt, and restore throws.
  // restore() throws cartpole::Error for a snapshot of another type or of the wrong size.
  virtual std::optional<ControllerSnapshot> snapshot() const { return std::nullopt; }
  virtual void restore(const ControllerSnapshot& snapshot);

  // A controller whose law is F = -K s on the sensed s = [x, x_dot, theta, theta_dot] (static,
  // linear state feedback) gives K; the others nullopt. The predicted margins of
  // `cartpole margins` (src/margins/loop_margins.h) exist only for such a law.
  virtual std::optional<std::array<double, 4>> linear_state_feedback() const { return std::nullopt; }
};

// For restore(): throws cartpole::Error unless the snapshot is of `type` with `size` values.
void check_snapshot_shape(const ControllerSnapshot& snapshot, const std::string& type, size_t size);

}  // namespace cartpole
