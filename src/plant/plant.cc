#include "cartpole/plant/plant.h"

#include "cartpole/core/error.h"

namespace cartpole {

// The defaults of an engine that keeps no snapshot of its own state.
PlantSnapshot Plant::snapshot() const {
  throw Error("the '" + name() + "' engine cannot save its state (Plant::can_snapshot is false)");
}

void Plant::restore(const PlantSnapshot&) {
  throw Error("the '" + name() + "' engine cannot restore a saved state (Plant::can_snapshot is false)");
}

void check_snapshot_engine(const PlantSnapshot& snapshot, const std::string& engine, size_t coordinates) {
  if (snapshot.engine != engine) {
    throw Error("plant state: saved from the '" + snapshot.engine + "' engine, this plant is '" + engine + "'");
  }
  if (snapshot.coordinates.size() != coordinates) {
    throw Error("plant state: expected " + std::to_string(coordinates) + " engine coordinates, found " +
                std::to_string(snapshot.coordinates.size()));
  }
}

}  // namespace cartpole
