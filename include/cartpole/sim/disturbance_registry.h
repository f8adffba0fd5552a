// The disturbance kinds a scenario can list (`disturbances: [{kind: ..., ...}]`), one entry per
// kind: its name, description, the unit of its telemetry magnitude, the table of its own fields,
// and a reader that validates an entry into a DisturbanceRecipe when the scenario is loaded. The
// recipe binds to a model (link names to indices) as an AppliedDisturbance, which says what the
// disturbance adds to the plant's disturbance channels over a step and how it is drawn.
//
// The generic keys of every entry (kind, label and the schedule: windows | pulse_train | always)
// are read by the scenario (src/sim/disturbances.h); a kind reads only its own fields, through a
// FieldSource (its FieldTable, core/parameters.h), so a kind needs no YAML and can be added from a
// program of its own (docs/extending.md).
#pragma once

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "cartpole/core/disturbance_drawing.h"
#include "cartpole/core/parameters.h"
#include "cartpole/core/registry.h"
#include "cartpole/core/schedule.h"
#include "cartpole/model/model_description.h"
#include "cartpole/plant/plant.h"

namespace cartpole {

// What binding is told about the model.
struct DisturbanceBinding {
  const ModelDescription& model;
  Eigen::Vector3d a_W;         // unit pole axis in world (+ tilts toward +theta)
  Eigen::Vector3d e_W;         // unit cart axis in world
  double torque_per_unit_phi;  // N·m giving θ̈ = 1 rad/s² at θ = 0 (the paper's φ)
};

// One disturbance entry bound to a model. Called every physics step: no lookups, no allocation
// beyond the input vectors.
class AppliedDisturbance {
 public:
  virtual ~AppliedDisturbance() = default;
  // Whether it acts over the step [t, t + dt).
  virtual bool active(double t, double dt) const = 0;
  // Adds its input for the step to the disturbance channels of `input` (never to the actuation);
  // returns its signed magnitude in the kind's unit, for telemetry.
  virtual double apply(double dt, PlantInput& input) const = 0;
  virtual DisturbanceDrawing drawing() const = 0;
};

// A validated disturbance entry, made once per scenario load.
class DisturbanceRecipe {
 public:
  virtual ~DisturbanceRecipe() = default;
  // Throws cartpole::Error naming the scenario key for a model it cannot bind to (unknown link).
  virtual std::unique_ptr<AppliedDisturbance> bind(const DisturbanceBinding& binding, const Schedule& schedule) const = 0;
};

struct DisturbanceKind {
  std::string name;
  std::string description;
  std::string unit;               // of the telemetry magnitude dist_<label>
  std::vector<FieldInfo> fields;  // its own keys, besides kind, label and the schedule
  bool scheduled = true;          // false: acts at its own time (impulse) and takes no schedule
  // Reads the kind's own fields from the entry; unknown keys are refused by the caller.
  std::function<std::shared_ptr<const DisturbanceRecipe>(FieldSource& entry)> read;
};

using DisturbanceRegistry = Registry<DisturbanceKind>;

// The process-wide registry with the built-in kinds (src/sim/builtin_disturbances.cc).
DisturbanceRegistry& disturbance_registry();

}  // namespace cartpole
