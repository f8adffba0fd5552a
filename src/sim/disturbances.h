// External disturbances: what acts (a registered kind with its fields, disturbance_registry.h)
// and when (a schedule). They enter the plant on the disturbance channels of PlantInput, never as
// actuation.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "src/config/yaml_reader.h"
#include "cartpole/core/disturbance_drawing.h"
#include "cartpole/core/schedule.h"
#include "cartpole/model/model_description.h"
#include "cartpole/plant/plant.h"
#include "cartpole/sim/disturbance_registry.h"

namespace cartpole {

// One entry of a scenario's `disturbances` list, validated at load, not yet bound to a model.
struct DisturbanceSpec {
  std::string kind;   // a name in disturbance_registry()
  std::string label;  // telemetry column dist_<label>, HUD text
  std::string unit;   // of its magnitude (the kind's)
  Schedule schedule;  // empty for kinds that are not scheduled (impulse)
  std::shared_ptr<const DisturbanceRecipe> recipe;
};

// Reads entry `index` of the list: kind, label (default <kind><index>), the schedule (windows |
// pulse_train | always, pulse trains expanded up to `duration`), then the kind's own fields.
// Throws cartpole::Error with file:line:key for anything wrong.
DisturbanceSpec read_disturbance(YamlReader entry, size_t index, double duration);

// One entry from YAML text, e.g. "{kind: paper_phi, phi: 10, windows: [[2.5, 7.5]]}", for code
// that builds disturbances without a scenario file; `origin` names it in messages.
DisturbanceSpec parse_disturbance(const std::string& yaml, const std::string& origin, double duration);

// The disturbances of a run, bound to the model.
// The telemetry column of a disturbance: "dist_<label> [<unit>]".
std::string disturbance_column_name(const std::string& label, const std::string& unit);

class Disturbances {
 public:
  // Throws cartpole::Error naming the scenario key of an entry that cannot bind (unknown link).
  Disturbances(const std::vector<DisturbanceSpec>& specs, const ModelDescription& model,
               const Eigen::Vector3d& gravity_W);

  // Adds the disturbances active over the step [t, t + dt) to `input`; fills `magnitudes` with
  // each entry's signed magnitude in its telemetry unit (0 when off).
  void apply(double t, double dt, PlantInput& input, std::vector<double>& magnitudes) const;

  size_t size() const { return applied_.size(); }
  const std::vector<std::string>& labels() const { return labels_; }
  const std::vector<Schedule>& schedules() const { return schedules_; }
  // Telemetry column name with unit of each entry: "dist_<label> [<unit>]".
  std::vector<std::string> column_names() const;
  // What the renderer draws for each entry.
  std::vector<DisturbanceDrawing> drawings() const;
  // Pole torque [N·m] equivalent to phi = 1 rad/s² at theta = 0 for this model.
  double torque_per_unit_phi() const { return torque_per_unit_phi_; }

 private:
  std::vector<std::unique_ptr<AppliedDisturbance>> applied_;
  std::vector<std::string> labels_;
  std::vector<std::string> units_;
  std::vector<Schedule> schedules_;
  double torque_per_unit_phi_ = 0.0;
};

}  // namespace cartpole
