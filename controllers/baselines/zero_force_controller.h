// The `none` controller: F = 0 always, for open-loop runs (free swing, disturbance response).
// It is a registered type like any other, so no code path treats "no controller" specially.
#pragma once

#include <string>
#include <vector>

#include "cartpole/controllers/controller.h"
#include "cartpole/controllers/controller_registry.h"

namespace cartpole {

class ZeroForceController final : public Controller {
 public:
  std::string type() const override { return "none"; }
  void reset() override {}
  double update(const SensedState&) override { return 0.0; }
  const std::vector<std::string>& channel_names() const override;
  std::vector<double> channel_values() const override { return {}; }
  // Nothing to keep: an empty snapshot.
  std::optional<ControllerSnapshot> snapshot() const override { return ControllerSnapshot{type(), {}}; }
  void restore(const ControllerSnapshot& snapshot) override { check_snapshot_shape(snapshot, type(), 0); }
};

ControllerType zero_force_controller_type();

}  // namespace cartpole
