// The field tables of the scenario sections that have a fixed set of fields (sensor channels,
// actuator, termination, metrics). The readers read through them, and `cartpole list sections`
// and docs/reference.md print them, so each field's name, unit, default, range and meaning is
// stated once. Private to src/scenario/ and the list command.
#pragma once

#include <string>
#include <vector>

#include "cartpole/core/parameters.h"
#include "cartpole/sim/actuator.h"
#include "cartpole/sim/sensors.h"
#include "src/scenario/scenario.h"

namespace cartpole {

// A sensor channel's fields: x (position), x_dot, theta (angular), theta_dot.
const FieldTable<SensorChannelConfig>& sensor_channel_fields(bool velocity, bool angular);
// actuator: force_limit, rate_limit, gain.
const FieldTable<ActuatorConfig>& actuator_fields();
// termination: fall_angle, track_margin (members of the Scenario).
const FieldTable<Scenario>& termination_fields();
// metrics: settling_band.
const FieldTable<MetricSettings>& metric_settings_fields();

struct SectionFields {
  std::string key;  // "sensors.theta", "actuator"
  std::string description;
  std::vector<FieldInfo> fields;
};
// Every section above, in the order a scenario file lists them.
std::vector<SectionFields> scenario_section_fields();

}  // namespace cartpole
