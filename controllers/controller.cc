#include "cartpole/controllers/controller.h"

namespace cartpole {

void Controller::restore(const ControllerSnapshot&) {
  throw Error("controller '" + type() + "' cannot restore a saved state (it keeps no snapshot of its own)");
}

void check_snapshot_shape(const ControllerSnapshot& snapshot, const std::string& type, size_t size) {
  if (snapshot.type != type) {
    throw Error("controller state: saved from a '" + snapshot.type + "' controller, this one is '" + type + "'");
  }
  if (snapshot.values.size() != size) {
    throw Error("controller state: a '" + type + "' controller keeps " + std::to_string(size) +
                " values here, the saved state has " + std::to_string(snapshot.values.size()));
  }
}

}  // namespace cartpole
