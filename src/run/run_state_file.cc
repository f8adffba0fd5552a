#include "src/run/run_state_file.h"

#include <cmath>
#include <limits>
#include <sstream>
#include <nlohmann/json.hpp>

#include "cartpole/core/error.h"
#include "src/core/input_file.h"
#include "src/io/file_digest.h"
#include "src/io/json_file.h"

namespace cartpole {
namespace {

using Json = nlohmann::ordered_json;
constexpr const char* kFormat = "cartpole run state";

// nlohmann writes doubles as the shortest text that reads back to the same bits; JSON has no
// non-finite numbers, so those are strings.
Json number(double v) {
  if (std::isfinite(v)) return v;
  if (std::isnan(v)) return "nan";
  return v > 0 ? "inf" : "-inf";
}

Json numbers(const std::vector<double>& values) {
  Json out = Json::array();
  for (const double v : values) out.push_back(number(v));
  return out;
}

// The standard library's exact text of a generator or distribution (what operator>> reads back).
template <typename Engine>
std::string as_text(const Engine& engine) {
  std::ostringstream text;
  text << engine;
  return text.str();
}

Json joint_state(const JointState& s) {
  return Json::array({number(s.x), number(s.x_dot), number(s.theta), number(s.theta_dot)});
}

Json content_of(const RunState& s, const RunStateOrigin& origin) {
  Json o = {{"scenario", origin.scenario},
            {"scenario_file", origin.scenario_file},
            {"plant", origin.plant},
            {"model", origin.model},
            {"model_sha256", origin.model_sha256}};
  const PlantSnapshot& p = s.plant;
  Json plant = {{"engine", p.engine},
                {"state", joint_state(p.state)},
                {"coordinates", numbers(p.coordinates)},
                {"time", number(p.time)},
                {"joint_damping", Json::array({number(p.joint_forces.damping[0]), number(p.joint_forces.damping[1])})},
                {"joint_friction", Json::array({number(p.joint_forces.friction[0]), number(p.joint_forces.friction[1])})},
                {"joint_stuck", Json::array({p.joint_forces.stuck[0], p.joint_forces.stuck[1]})}};
  Json channels = Json::array();
  for (const SensorChannelSnapshot& c : s.sensors.channels) {
    const SensorHold& h = c.hold;
    channels.push_back({{"generator", as_text(c.generator)},
                        {"distribution", as_text(c.distribution)},
                        {"next_sample_time", number(h.next_sample_time)},
                        {"has_sample", h.has_sample},
                        {"held", number(h.held)},
                        {"last_position_sample", number(h.last_position_sample)},
                        {"last_position_time", number(h.last_position_time)},
                        {"has_position_sample", h.has_position_sample},
                        {"filtered", number(h.filtered)}});
  }
  Json history = Json::array();
  for (const JointState& h : s.sensors.history) history.push_back(joint_state(h));
  Json state = {{"step", s.step},
                {"dt", number(s.dt)},
                {"time", number(s.time())},
                {"control_steps", s.control_steps},
                {"command", number(s.command)},
                {"sensed", Json::array({number(s.sensed.t), number(s.sensed.x), number(s.sensed.x_dot),
                                        number(s.sensed.theta), number(s.sensed.theta_dot)})},
                {"controller_channels", numbers(s.channels)},
                {"disturbance_values", numbers(s.disturbance_values)},
                {"plant", plant},
                {"sensors", {{"t", number(s.sensors.t)}, {"history", history}, {"channels", channels}}},
                {"actuator", {{"applied", number(s.actuator.applied)}, {"limiting", s.actuator.limiting}}},
                {"controller", {{"type", s.controller.type}, {"values", numbers(s.controller.values)}}}};
  return Json{{"origin", o}, {"state", state}};
}

// A checked walk of the parsed file: every read names its field, and every object must hold
// exactly the keys read from it (an unknown key is as much damage as a missing one).
class Reader {
 public:
  Reader(const Json& node, std::string path, std::string field) : node_(node), path_(std::move(path)), field_(std::move(field)) {}

  [[noreturn]] void fail(const std::string& what) const {
    throw Error(path_ + ": " + (field_.empty() ? "" : field_ + ": ") + what);
  }
  std::string found() const {
    if (node_.is_null()) return "null";
    if (node_.is_string()) return "a string";
    if (node_.is_boolean()) return "a boolean";
    if (node_.is_number()) return "a number";
    if (node_.is_array()) return "a list of " + std::to_string(node_.size());
    return "an object";
  }
  Reader at(const std::string& key) const {
    if (!node_.is_object()) fail("expected an object, found " + found());
    const auto it = node_.find(key);
    if (it == node_.end()) Reader(node_, path_, join(key)).fail("missing");
    return Reader(*it, path_, join(key));
  }
  Reader at(size_t index) const { return Reader(node_.at(index), path_, field_ + "[" + std::to_string(index) + "]"); }
  size_t list(size_t expected = std::numeric_limits<size_t>::max()) const {
    if (!node_.is_array()) fail("expected a list, found " + found());
    if (expected != std::numeric_limits<size_t>::max() && node_.size() != expected) {
      fail("expected a list of " + std::to_string(expected) + ", found " + std::to_string(node_.size()) + " items");
    }
    return node_.size();
  }
  void keys(std::initializer_list<const char*> allowed) const {
    if (!node_.is_object()) fail("expected an object, found " + found());
    for (auto it = node_.begin(); it != node_.end(); ++it) {
      bool known = false;
      for (const char* k : allowed) known = known || it.key() == k;
      if (!known) Reader(it.value(), path_, join(it.key())).fail("not a field of a run state");
    }
  }
  double real() const {
    if (node_.is_number()) return node_.get<double>();
    if (node_.is_string()) {
      const std::string& s = node_.get_ref<const std::string&>();
      if (s == "nan") return std::numeric_limits<double>::quiet_NaN();
      if (s == "inf") return std::numeric_limits<double>::infinity();
      if (s == "-inf") return -std::numeric_limits<double>::infinity();
    }
    fail("expected a number (or \"nan\", \"inf\", \"-inf\"), found " + found());
  }
  double finite() const {
    const double v = real();
    if (!std::isfinite(v)) fail("expected a finite number, found " + std::to_string(v));
    return v;
  }
  long long integer(long long lowest, long long highest) const {
    if (!node_.is_number_integer()) fail("expected a whole number, found " + found());
    const long long v = node_.get<long long>();
    if (v < lowest || v > highest) {
      fail("expected " + std::to_string(lowest) + " to " + std::to_string(highest) + ", found " + std::to_string(v));
    }
    return v;
  }
  bool boolean() const {
    if (!node_.is_boolean()) fail("expected true or false, found " + found());
    return node_.get<bool>();
  }
  std::string text() const {
    if (!node_.is_string()) fail("expected a string, found " + found());
    return node_.get<std::string>();
  }
  // A standard-library engine or distribution from its text (operator>>), all of it.
  template <typename Engine>
  void parse_into(Engine& engine, const char* expected) const {
    std::istringstream in(text());
    Engine parsed;
    in >> parsed;
    if (in.fail() || !(in >> std::ws).eof()) fail(std::string("expected ") + expected + ", found text that does not parse as one");
    engine = parsed;
  }
  std::vector<double> reals() const {
    std::vector<double> out(list());
    for (size_t i = 0; i < out.size(); ++i) out[i] = at(i).real();
    return out;
  }
  JointState joint_state() const {
    list(4);
    return JointState{at(0).real(), at(1).real(), at(2).real(), at(3).real()};
  }

 private:
  std::string join(const std::string& key) const { return field_.empty() ? key : field_ + "." + key; }
  const Json& node_;
  std::string path_, field_;
};

PlantSnapshot read_plant(const Reader& r) {
  r.keys({"engine", "state", "coordinates", "time", "joint_damping", "joint_friction", "joint_stuck"});
  PlantSnapshot p;
  p.engine = r.at("engine").text();
  p.state = r.at("state").joint_state();
  p.coordinates = r.at("coordinates").reals();
  p.time = r.at("time").finite();
  for (const char* key : {"joint_damping", "joint_friction", "joint_stuck"}) r.at(key).list(2);
  for (size_t j = 0; j < 2; ++j) {
    p.joint_forces.damping[static_cast<Eigen::Index>(j)] = r.at("joint_damping").at(j).real();
    p.joint_forces.friction[static_cast<Eigen::Index>(j)] = r.at("joint_friction").at(j).real();
    p.joint_forces.stuck[j] = r.at("joint_stuck").at(j).boolean();
  }
  return p;
}

SensorsSnapshot read_sensors(const Reader& r, long long step) {
  r.keys({"t", "history", "channels"});
  SensorsSnapshot s;
  s.t = r.at("t").finite();
  const Reader history = r.at("history");
  const size_t n = history.list();
  if (static_cast<long long>(n) > step) history.fail("holds " + std::to_string(n) + " states, more than the " +
                                                     std::to_string(step) + " steps the run had made");
  for (size_t i = 0; i < n; ++i) s.history.push_back(history.at(i).joint_state());
  const Reader channels = r.at("channels");
  channels.list(4);
  for (size_t i = 0; i < 4; ++i) {
    const Reader c = channels.at(i);
    c.keys({"generator", "distribution", "next_sample_time", "has_sample", "held", "last_position_sample",
            "last_position_time", "has_position_sample", "filtered"});
    SensorChannelSnapshot& out = s.channels[i];
    c.at("generator").parse_into(out.generator, "a std::mt19937_64 state");
    c.at("distribution").parse_into(out.distribution, "a std::normal_distribution<double> state");
    SensorHold& h = out.hold;
    h.next_sample_time = c.at("next_sample_time").finite();
    h.has_sample = c.at("has_sample").boolean();
    h.held = c.at("held").real();
    h.last_position_sample = c.at("last_position_sample").real();
    h.last_position_time = c.at("last_position_time").finite();
    h.has_position_sample = c.at("has_position_sample").boolean();
    h.filtered = c.at("filtered").real();
  }
  return s;
}

RunState read_state(const Reader& r) {
  r.keys({"step", "dt", "time", "control_steps", "command", "sensed", "controller_channels", "disturbance_values",
          "plant", "sensors", "actuator", "controller"});
  RunState s;
  s.step = r.at("step").integer(0, std::numeric_limits<long long>::max() / 2);
  s.dt = r.at("dt").finite();
  if (!(s.dt > 0.0)) r.at("dt").fail("expected a positive physics step, found " + std::to_string(s.dt));
  if (r.at("time").finite() != s.time()) r.at("time").fail("does not equal step × dt");
  s.control_steps = static_cast<int>(r.at("control_steps").integer(1, std::numeric_limits<int>::max()));
  s.command = r.at("command").real();
  const Reader sensed = r.at("sensed");
  sensed.list(5);
  s.sensed = SensedState{sensed.at(0).real(), sensed.at(1).real(), sensed.at(2).real(), sensed.at(3).real(),
                         sensed.at(4).real()};
  s.channels = r.at("controller_channels").reals();
  s.disturbance_values = r.at("disturbance_values").reals();
  s.plant = read_plant(r.at("plant"));
  s.sensors = read_sensors(r.at("sensors"), s.step);
  const Reader actuator = r.at("actuator");
  actuator.keys({"applied", "limiting"});
  s.actuator = ActuatorSnapshot{actuator.at("applied").real(), actuator.at("limiting").boolean()};
  const Reader controller = r.at("controller");
  controller.keys({"type", "values"});
  s.controller = ControllerSnapshot{controller.at("type").text(), controller.at("values").reals()};
  return s;
}

}  // namespace

std::string run_state_file_text(const RunState& state, const RunStateOrigin& origin) {
  const Json content = content_of(state, origin);
  Json file = {{"format", kFormat}, {"version", kRunStateFormatVersion}};
  file["origin"] = content["origin"];
  file["state"] = content["state"];
  // The checksum covers the content exactly as written (one line each, below), so a reader can
  // verify it before trusting any field.
  file["content_sha256"] = sha256_hex(content.dump());
  return file.dump(1) + "\n";
}

SavedRunState read_run_state_file(const std::string& path) {
  const std::string bytes = read_input_file(path, "run state file");
  const Json file = parse_json_text(bytes, path);
  const Reader top(file, path, "");
  if (!file.is_object() || !file.contains("format") || file["format"] != kFormat) {
    throw Error(path + ": not a cartpole run state (a file written by cartpole run --save-state-at has \"format\": \"" +
                kFormat + "\")");
  }
  const long long version = top.at("version").integer(0, std::numeric_limits<int>::max());
  if (version != kRunStateFormatVersion) {
    throw Error(path + ": a run state of format version " + std::to_string(version) + "; this cartpole reads version " +
                std::to_string(kRunStateFormatVersion));
  }
  top.keys({"format", "version", "origin", "state", "content_sha256"});
  const std::string recorded = top.at("content_sha256").text();
  const Json checked = {{"origin", file.at("origin")}, {"state", file.at("state")}};
  if (sha256_hex(checked.dump()) != recorded) {
    throw Error(path + ": damaged: its content does not match its content_sha256 (edited or truncated?)");
  }
  SavedRunState saved;
  const Reader origin = top.at("origin");
  origin.keys({"scenario", "scenario_file", "plant", "model", "model_sha256"});
  saved.origin = RunStateOrigin{origin.at("scenario").text(), origin.at("scenario_file").text(),
                                origin.at("plant").text(), origin.at("model").text(),
                                origin.at("model_sha256").text()};
  saved.state = read_state(top.at("state"));
  saved.sha256 = sha256_hex(bytes);
  return saved;
}

}  // namespace cartpole
