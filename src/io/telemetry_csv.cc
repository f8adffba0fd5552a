#include "src/io/telemetry_csv.h"

#include "src/core/number_format.h"

namespace cartpole {

std::string telemetry_csv(const Tape& tape, int decimation) {
  std::string out;
  out += "t [s],x [m],x_dot [m/s],theta [rad],theta_dot [rad/s],"
         "sensed_x [m],sensed_x_dot [m/s],sensed_theta [rad],sensed_theta_dot [rad/s],"
         "force_command [N],force_applied [N],actuator_limiting [1]";
  for (const std::string& column : tape.disturbance_columns) out += "," + column;
  for (const std::string& channel : tape.controller_channels) out += ",ctrl_" + channel;
  out += '\n';
  const size_t n = tape.rows();
  const size_t step = static_cast<size_t>(decimation < 1 ? 1 : decimation);
  auto add = [&out](double v) {
    out += ',';
    out += format_double(v);
  };
  for (size_t k = 0; k < n; k += step) {
    // Always include the final row so the file ends at the run's end time.
    out += format_double(tape.t[k]);
    const JointState& q = tape.true_state[k];
    const SensedState& s = tape.sensed[k];
    add(q.x), add(q.x_dot), add(q.theta), add(q.theta_dot);
    add(s.x), add(s.x_dot), add(s.theta), add(s.theta_dot);
    add(tape.force_command[k]), add(tape.force_applied[k]);
    out += tape.actuator_limiting[k] != 0 ? ",1" : ",0";
    for (size_t d = 0; d < tape.disturbance_columns.size(); ++d) add(tape.disturbance(k, d));
    for (size_t c = 0; c < tape.controller_channels.size(); ++c) add(tape.controller(k, c));
    out += '\n';
    if (k + step >= n && k + 1 != n) k = n - 1 - step;  // jump to the last row next
  }
  return out;
}

}  // namespace cartpole
