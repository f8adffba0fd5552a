#include "cartpole/scenario/scenario.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "cartpole/core/error.h"
#include "cartpole/core/number_format.h"
#include "cartpole/config/yaml_reader.h"

namespace cartpole {
namespace fs = std::filesystem;

namespace {

// Splits "a.b[2].c" into {"a", "b", "[2]", "c"}.
std::vector<std::string> split_key_path(const std::string& key) {
  std::vector<std::string> parts;
  std::string current;
  for (char c : key) {
    if (c == '.' || c == '[') {
      if (!current.empty()) parts.push_back(current);
      current = c == '[' ? "[" : "";
    } else if (c == ']') {
      parts.push_back(current + "]");
      current.clear();
    } else {
      current += c;
    }
  }
  if (!current.empty()) parts.push_back(current);
  return parts;
}

// Applies one --set override "key.path=value" to the tree; returns the normalized key path.
std::string apply_override(YAML::Node root, const std::string& file, const std::string& assignment) {
  const size_t eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw Error(file + ": --set '" + assignment + "': expected key.path=value");
  }
  const std::string key = assignment.substr(0, eq);
  const std::string text = assignment.substr(eq + 1);
  YAML::Node value;
  try {
    value = YAML::Load(text);
  } catch (const YAML::Exception&) {
    value = YAML::Node(text);  // not YAML: take it as a plain string
  }
  const std::vector<std::string> parts = split_key_path(key);
  std::vector<YAML::Node> chain{root};
  for (size_t i = 0; i + 1 < parts.size(); ++i) {
    YAML::Node parent = chain.back();
    const std::string& part = parts[i];
    if (part.front() == '[') {
      const size_t index = std::stoul(part.substr(1, part.size() - 2));
      if (!parent.IsSequence() || index >= parent.size()) {
        throw Error(file + ": --set " + key + ": there is no entry " + part + " to set");
      }
      chain.push_back(parent[index]);
    } else {
      if (parent.IsDefined() && !parent.IsNull() && !parent.IsMap()) {
        throw Error(file + ": --set " + key + ": '" + part + "' is not inside a mapping");
      }
      if (!parent[part].IsDefined() || parent[part].IsNull()) parent[part] = YAML::Node(YAML::NodeType::Map);
      chain.push_back(parent[part]);
    }
  }
  YAML::Node parent = chain.back();
  const std::string& last = parts.back();
  if (last.front() == '[') {
    const size_t index = std::stoul(last.substr(1, last.size() - 2));
    if (!parent.IsSequence() || index >= parent.size()) {
      throw Error(file + ": --set " + key + ": there is no entry " + last + " to set");
    }
    parent[index] = value;
  } else {
    parent[last] = value;
  }
  std::string normalized;
  for (const std::string& part : parts) {
    normalized += (normalized.empty() || part.front() == '[') ? part : "." + part;
  }
  return normalized;
}

SensorChannelConfig read_channel(YamlReader r, bool velocity, bool angular) {
  SensorChannelConfig c;
  const std::string unit = angular ? (velocity ? "rad/s" : "rad") : (velocity ? "m/s" : "m");
  c.noise_std = r.number("noise_std", c.noise_std, Domain::non_negative, unit);
  c.bias = r.number("bias", c.bias, Domain::any, unit);
  if (angular && !velocity && r.has("counts_per_revolution")) {
    const long long counts = r.integer("counts_per_revolution", std::nullopt, 1);
    c.resolution = 2.0 * M_PI / static_cast<double>(counts);
  }
  c.resolution = r.number("resolution", c.resolution, Domain::non_negative, unit + " per count");
  c.delay = r.number("delay", c.delay, Domain::non_negative, "s");
  c.rate_hz = r.number("rate_hz", c.rate_hz, Domain::non_negative, "Hz");
  if (velocity) {
    c.source = r.choice("source", {"measured", "finite_difference"}, "measured") == "measured"
                   ? VelocitySource::measured
                   : VelocitySource::finite_difference;
    c.filter_time_constant = r.number("filter_time_constant", c.filter_time_constant, Domain::non_negative, "s");
    // Settings that the chosen source would ignore are errors, not silent no-ops.
    if (c.source == VelocitySource::finite_difference) {
      const std::pair<const char*, double> measured_only[] = {
          {"noise_std", c.noise_std}, {"bias", c.bias}, {"resolution", c.resolution}, {"delay", c.delay},
          {"rate_hz", c.rate_hz}};
      for (const auto& [key, value] : measured_only) {
        if (value != 0.0) {
          r.fail(key, "applies only to source: measured; a finite-difference velocity inherits the noise, "
                      "quantization, delay and rate of its position channel");
        }
      }
    } else if (c.filter_time_constant != 0.0) {
      r.fail("filter_time_constant", "applies only to source: finite_difference");
    }
  }
  r.finish();
  return c;
}

std::string scalar_text(const YAML::Node& node) {
  if (node.IsScalar()) return node.Scalar();
  // Sequences become the controller tables' text form: rows ';', entries ','.
  std::string out;
  if (node.IsSequence()) {
    for (size_t i = 0; i < node.size(); ++i) {
      if (i > 0) out += node[i].IsSequence() ? "; " : ", ";
      out += scalar_text(node[i]);
    }
  }
  return out;
}

}  // namespace

Scenario load_scenario(const std::string& path, const std::vector<std::string>& overrides) {
  auto source = std::make_shared<YamlSource>();
  source->file = path;
  std::ifstream in(path);
  if (!in) throw Error(path + ": cannot open scenario file (does it exist and is it readable?)");
  std::stringstream contents;
  contents << in.rdbuf();
  YAML::Node root;
  try {
    root = YAML::Load(contents.str());
  } catch (const YAML::ParserException& e) {
    throw Error(path + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) +
                ": malformed YAML: " + e.msg);
  }
  if (!root.IsMap()) throw Error(path + ": expected a mapping of scenario keys at the top, got " + describe_yaml(root));
  for (const std::string& assignment : overrides) {
    source->command_line_keys.insert(apply_override(root, path, assignment));
  }

  Scenario s;
  s.file = path;
  s.resolved = YAML::Node(YAML::NodeType::Map);
  YamlReader r(root, "", source, s.resolved);
  r.require_known_keys({"name", "description", "model", "cart_joint", "pole_joint", "plant", "gravity",
                        "initial_state", "duration", "seed", "controller", "sensors", "actuator",
                        "disturbances", "termination", "metrics", "outputs"});
  s.name = r.text("name", fs::path(path).stem().string());
  s.description = r.text("description", s.description);

  const std::string model = r.text("model", std::nullopt);
  const fs::path model_path = fs::path(model).is_absolute() ? fs::path(model) : fs::path(path).parent_path() / model;
  if (!fs::is_regular_file(model_path)) {
    r.fail("model", "model file not found: '" + model_path.string() + "' (paths are relative to the scenario file)");
  }
  s.model_path = fs::absolute(model_path).lexically_normal().string();
  s.resolved["model"] = s.model_path;
  s.cart_joint = r.text("cart_joint", s.cart_joint);
  s.pole_joint = r.text("pole_joint", s.pole_joint);

  {
    YamlReader p = r.mapping("plant");
    const EngineRegistry& engines = engine_registry();
    s.engine = p.choice("engine", engines.names(), s.engine);
    const PlantEngine& engine = engines.get(s.engine, p.where("engine"));
    s.dt = p.number("dt", s.dt, Domain::positive, "s");
    // The rest of the section is the engine's own settings, named by its field table.
    std::vector<std::string> known = {"engine", "dt"};
    for (const FieldInfo& field : engine.fields) known.push_back(field.name);
    p.require_known_keys(known);
    std::vector<Parameter> parameters;
    for (const auto& [key, node] : p.take_remaining()) {
      if (!node.IsScalar()) p.fail(key, "expected a value, got " + describe_yaml(node));
      parameters.push_back({key, node.Scalar(), p.where(key)});
    }
    s.plant = engine.configure(parameters);
    for (const auto& [name, value] : s.plant->resolved_fields()) p.set_resolved(name, YAML::Node(value));
  }
  s.gravity = r.number("gravity", s.gravity, Domain::non_negative, "m/s^2");
  {
    YamlReader q = r.mapping("initial_state");
    s.initial_state.x = q.number("x", s.initial_state.x, Domain::any, "m");
    s.initial_state.x_dot = q.number("x_dot", s.initial_state.x_dot, Domain::any, "m/s");
    s.initial_state.theta = q.number("theta", s.initial_state.theta, Domain::any, "rad");
    s.initial_state.theta_dot = q.number("theta_dot", s.initial_state.theta_dot, Domain::any, "rad/s");
    q.finish();
  }
  s.duration = r.number("duration", std::nullopt, Domain::positive, "s");
  s.seed = static_cast<std::uint64_t>(r.integer("seed", std::nullopt, 0));

  {
    YamlReader c = r.mapping("controller");
    const ControllerRegistry& registry = controller_registry();
    s.controller_type = c.choice("type", registry.names(), std::nullopt);
    s.control_rate_hz = c.number("rate_hz", s.control_rate_hz, Domain::positive, "Hz");
    const double steps = 1.0 / (s.control_rate_hz * s.dt);
    const double rounded = std::round(steps);
    if (rounded < 1.0 || std::abs(steps - rounded) > 1e-9 * steps) {
      std::ostringstream msg;
      msg << "control period 1/rate_hz = " << 1.0 / s.control_rate_hz
          << " s must be a whole multiple (>= 1) of plant.dt = " << s.dt << " s (got " << steps << " steps)";
      c.fail("rate_hz", msg.str());
    }
    s.control_steps = static_cast<int>(rounded);
    std::vector<ControllerParameter> parameters;
    for (const auto& [key, node] : c.take_remaining()) {
      if (node.IsMap()) c.fail(key, "expected a value, got a mapping");
      parameters.push_back({key, scalar_text(node), c.where(key)});
    }
    ControllerContext context;
    context.control_period = 1.0 / s.control_rate_hz;
    context.scenario_file = path;
    context.scenario_directory = fs::absolute(fs::path(path)).parent_path().string();
    s.controller = registry.get(s.controller_type, c.where("type")).configure(parameters, context);
    for (const auto& [name, value] : s.controller->resolved_fields()) c.set_resolved(name, YAML::Node(value));
    c.finish();
  }
  {
    YamlReader sensors = r.mapping("sensors");
    s.sensors.x = read_channel(sensors.mapping("x"), false, false);
    s.sensors.x_dot = read_channel(sensors.mapping("x_dot"), true, false);
    s.sensors.theta = read_channel(sensors.mapping("theta"), false, true);
    s.sensors.theta_dot = read_channel(sensors.mapping("theta_dot"), true, true);
    sensors.finish();
  }
  {
    YamlReader a = r.mapping("actuator");
    s.actuator.force_limit = a.number("force_limit", s.actuator.force_limit, Domain::positive, "N");
    s.actuator.rate_limit = a.number("rate_limit", s.actuator.rate_limit, Domain::positive, "N/s");
    a.finish();
  }
  {
    std::vector<YamlReader> entries = r.sequence_of_mappings("disturbances");
    for (size_t i = 0; i < entries.size(); ++i) s.disturbances.push_back(read_disturbance(entries[i], i, s.duration));
  }
  {
    YamlReader t = r.mapping("termination");
    s.fall_angle = t.number("fall_angle", s.fall_angle, Domain::positive, "rad");
    s.track_margin = t.number("track_margin", s.track_margin, Domain::non_negative, "m");
    t.finish();
  }
  {
    YamlReader m = r.mapping("metrics");
    s.metrics.settling_band = m.number("settling_band", s.metrics.settling_band, Domain::positive, "rad");
    m.finish();
  }
  {
    YamlReader o = r.mapping("outputs");
    s.outputs.telemetry_decimation = static_cast<int>(o.integer("telemetry_decimation", s.outputs.telemetry_decimation, 1));
    YamlReader v = o.mapping("video");
    VideoSettings& video = s.outputs.video;
    video.enabled = v.boolean("enabled", video.enabled);
    video.format = v.choice("format", {"mp4", "png"}, video.format);
    video.fps = v.number("fps", video.fps, Domain::positive, "Hz");
    video.width = static_cast<int>(v.integer("width", video.width, 1));
    video.height = static_cast<int>(v.integer("height", video.height, 1));
    video.camera = v.choice("camera", {"follow", "fixed"}, video.camera);
    video.fov_deg = v.number("fov_deg", video.fov_deg, Domain::positive, "deg");
    video.distance = v.number("distance", video.distance, Domain::positive, "m");
    video.crf = static_cast<int>(v.integer("crf", video.crf, 0));
    video.preset = v.text("preset", video.preset);
    v.finish();
    o.finish();
  }
  r.finish();
  return s;
}

}  // namespace cartpole
