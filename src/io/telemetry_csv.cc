#include "src/io/telemetry_csv.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <sstream>

#include "cartpole/core/error.h"
#include "src/core/input_file.h"
#include "src/core/number_format.h"

namespace cartpole {

namespace {

// The state, the sensed state and the actuator, in this order; then the joint damping and
// friction (generalized forces) and the stuck flags (files written before those had none).
constexpr const char* kInputColumnNames[] = {
    "t [s]",         "x [m]",          "x_dot [m/s]",   "theta [rad]",       "theta_dot [rad/s]", "sensed_x [m]",
    "sensed_x_dot [m/s]", "sensed_theta [rad]", "sensed_theta_dot [rad/s]", "force_command [N]", "force_applied [N]",
    "actuator_limiting [1]"};
constexpr const char* kJointLoadColumnNames[] = {"cart_damping [N]",    "cart_friction [N]",    "cart_stuck [1]",
                                                 "pole_damping [N*m]", "pole_friction [N*m]", "pole_stuck [1]"};

std::string telemetry_header(const Tape& layout) {
  std::string out;
  for (const char* column : kInputColumnNames) out.append(out.empty() ? "" : ",").append(column);
  for (const char* column : kJointLoadColumnNames) out.append(",").append(column);
  for (const std::string& column : layout.disturbance_columns) out.append(",").append(column);
  for (const std::string& channel : layout.controller_channels) out.append(",ctrl_").append(channel);
  out += '\n';
  return out;
}

void append_row(std::string& out, const Tape& tape, size_t k) {
  auto add = [&out](double v) {
    out += ',';
    out += format_double(v);
  };
  out += format_double(tape.t[k]);
  const JointState& q = tape.true_state[k];
  const SensedState& s = tape.sensed[k];
  add(q.x), add(q.x_dot), add(q.theta), add(q.theta_dot);
  add(s.x), add(s.x_dot), add(s.theta), add(s.theta_dot);
  add(tape.force_command[k]), add(tape.force_applied[k]);
  out += tape.actuator_limiting[k] != 0 ? ",1" : ",0";
  const JointLoads loads = k < tape.joint_loads.size() ? tape.joint_loads[k] : JointLoads{};
  add(loads.cart_damping), add(loads.cart_friction);
  out += loads.cart_stuck ? ",1" : ",0";
  add(loads.pole_damping), add(loads.pole_friction);
  out += loads.pole_stuck ? ",1" : ",0";
  for (size_t d = 0; d < tape.disturbance_columns.size(); ++d) add(tape.disturbance(k, d));
  for (size_t c = 0; c < tape.controller_channels.size(); ++c) add(tape.controller(k, c));
  out += '\n';
}

}  // namespace

TelemetryCsvWriter::TelemetryCsvWriter(const Tape& layout, int decimation, std::function<void(const std::string&)> emit)
    : emit_(std::move(emit)), step_(static_cast<size_t>(decimation < 1 ? 1 : decimation)), buffer_(telemetry_header(layout)) {}

void TelemetryCsvWriter::add_rows(const Tape& chunk) {
  const size_t n = chunk.rows();
  for (size_t k = 0; k < n; ++k) {
    if ((next_row_ + k) % step_ == 0) append_row(buffer_, chunk, k);
  }
  last_skipped_.clear();
  if (n > 0 && (next_row_ + n - 1) % step_ != 0) append_row(last_skipped_, chunk, n - 1);
  next_row_ += n;
  flush_if_large();
}

void TelemetryCsvWriter::finish() {
  buffer_ += last_skipped_;  // always end at the run's end time
  last_skipped_.clear();
  emit_(buffer_);
  buffer_.clear();
}

void TelemetryCsvWriter::flush_if_large() {
  if (buffer_.size() < (size_t{1} << 20)) return;
  emit_(buffer_);
  buffer_.clear();
}

std::string telemetry_csv(const Tape& tape, int decimation) {
  std::string out;
  TelemetryCsvWriter writer(tape, decimation, [&out](const std::string& piece) { out += piece; });
  writer.add_rows(tape);
  writer.finish();
  return out;
}

namespace {

constexpr size_t kInputColumns = std::size(kInputColumnNames);
constexpr size_t kJointLoadColumnCount = std::size(kJointLoadColumnNames);

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

}  // namespace

Tape read_telemetry_csv(const std::string& path) {
  require_regular_file(path, "telemetry file");
  std::ifstream in(path);
  if (!in) throw Error(path + ": cannot open telemetry file");
  std::string line;
  if (!std::getline(in, line)) throw Error(path + ":1: empty telemetry file, expected a header row");
  const std::vector<std::string> header = split_csv_line(line);
  if (header.size() < kInputColumns || header[0] != "t [s]" || header[3] != "theta [rad]") {
    throw Error(path + ":1: not a cartpole telemetry header (expected 't [s],x [m],...', got '" +
                line.substr(0, 60) + "')");
  }
  const bool has_joint_loads = header.size() >= kInputColumns + kJointLoadColumnCount &&
                               header[kInputColumns] == kJointLoadColumnNames[0];
  const size_t fixed_columns = kInputColumns + (has_joint_loads ? kJointLoadColumnCount : 0);
  // Columns are read by position, so each must be the one the writer puts there.
  for (size_t c = 0; c < fixed_columns; ++c) {
    const char* expected = c < kInputColumns ? kInputColumnNames[c] : kJointLoadColumnNames[c - kInputColumns];
    if (header[c] != expected) {
      throw Error(path + ":1: column " + std::to_string(c + 1) + ": expected '" + expected + "', got '" + header[c] +
                  "'");
    }
  }
  Tape tape;
  for (size_t c = fixed_columns; c < header.size(); ++c) {
    if (header[c].rfind("dist_", 0) == 0) {
      tape.disturbance_columns.push_back(header[c]);
    } else if (header[c].rfind("ctrl_", 0) == 0) {
      tape.controller_channels.push_back(header[c].substr(5));
    } else {
      throw Error(path + ":1: column " + std::to_string(c + 1) + ": unexpected column '" + header[c] + "'");
    }
  }
  std::vector<double> row(header.size());
  for (size_t line_number = 2; std::getline(in, line); ++line_number) {
    const std::vector<std::string> cells = split_csv_line(line);
    if (cells.size() != header.size()) {
      throw Error(path + ":" + std::to_string(line_number) + ": expected " + std::to_string(header.size()) +
                  " columns, got " + std::to_string(cells.size()));
    }
    for (size_t c = 0; c < cells.size(); ++c) {
      char* end = nullptr;
      row[c] = std::strtod(cells[c].c_str(), &end);
      if (cells[c].empty() || *end != '\0') {
        throw Error(path + ":" + std::to_string(line_number) + ": column '" + header[c] +
                    "': expected a number, got '" + cells[c] + "'");
      }
    }
    // Everything made from a tape (plots, video frames, metrics) assumes time moves forward.
    if (!std::isfinite(row[0]) || (!tape.t.empty() && !(row[0] > tape.t.back()))) {
      throw Error(path + ":" + std::to_string(line_number) + ": column 't [s]': expected a finite time" +
                  (tape.t.empty() ? std::string() : " after the previous row's " + format_double(tape.t.back()) + " s") +
                  ", got '" + cells[0] + "'");
    }
    tape.t.push_back(row[0]);
    tape.true_state.push_back({row[1], row[2], row[3], row[4]});
    tape.sensed.push_back({row[0], row[5], row[6], row[7], row[8]});
    tape.force_command.push_back(row[9]);
    tape.force_applied.push_back(row[10]);
    tape.actuator_limiting.push_back(row[11] != 0.0 ? 1 : 0);
    if (has_joint_loads) {
      tape.joint_loads.push_back(JointLoads{row[12], row[13], row[15], row[16], row[14] != 0.0, row[17] != 0.0});
    }
    const size_t n_dist = tape.disturbance_columns.size();
    for (size_t d = 0; d < n_dist; ++d) tape.disturbance_values.push_back(row[fixed_columns + d]);
    for (size_t c = 0; c < tape.controller_channels.size(); ++c) {
      tape.controller_values.push_back(row[fixed_columns + n_dist + c]);
    }
  }
  if (tape.rows() == 0) throw Error(path + ": telemetry file has a header but no rows");
  return tape;
}

}  // namespace cartpole
