// The actuator, termination and metrics sections: their field tables and their listing with the
// sensor channels' (sensor_section.cc).
#include "src/scenario/section_fields.h"

namespace cartpole {

const FieldTable<ActuatorConfig>& actuator_fields() {
  using A = ActuatorConfig;
  static const FieldTable<A> table = [] {
    std::vector<FieldSpec<A>> fields = {
        number_field("force_limit", "N", &A::force_limit,
                     "largest force magnitude the actuator applies (the paper's F_max)",
                     FieldRange{.domain = Domain::positive}),
        number_field("rate_limit", "N/s", &A::rate_limit, "largest rate of change of the applied force",
                     FieldRange{.domain = Domain::positive}),
        number_field("gain", "1", &A::gain,
                     "applied force = gain × command, before the limits (a gain error, as `cartpole margins` "
                     "searches it)",
                     FieldRange{.domain = Domain::non_negative})};
    fields[0].info.default_text = "the cart joint's URDF effort limit, else .inf (none)";
    fields[1].info.default_text = ".inf (none)";
    return FieldTable<A>(std::move(fields));
  }();
  return table;
}

const FieldTable<Scenario>& termination_fields() {
  static const FieldTable<Scenario> table(
      {number_field("fall_angle", "rad", &Scenario::fall_angle, "|θ| at which the run ends as fallen",
                    FieldRange{.domain = Domain::positive}),
       number_field("track_margin", "m", &Scenario::track_margin,
                    "distance from a track end at which a finite-track run ends with track_limit",
                    FieldRange{.domain = Domain::non_negative})});
  return table;
}

const FieldTable<MetricSettings>& metric_settings_fields() {
  static const FieldTable<MetricSettings> table({number_field(
      "settling_band", "rad", &MetricSettings::settling_band,
      "absolute band of |θ| for settling_time and the recovery times", FieldRange{.domain = Domain::positive})});
  return table;
}

std::vector<SectionFields> scenario_section_fields() {
  return {{"sensors.x", "cart position channel", sensor_channel_fields(false, false).infos()},
          {"sensors.x_dot", "cart velocity channel", sensor_channel_fields(true, false).infos()},
          {"sensors.theta", "pole angle channel (an encoder)", sensor_channel_fields(false, true).infos()},
          {"sensors.theta_dot", "pole angular velocity channel", sensor_channel_fields(true, true).infos()},
          {"actuator", "the force path from the controller to the cart", actuator_fields().infos()},
          {"termination", "when a run ends early", termination_fields().infos()},
          {"metrics", "settings of the balance metrics", metric_settings_fields().infos()}};
}

}  // namespace cartpole
