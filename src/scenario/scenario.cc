#include "cartpole/scenario/scenario.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>

#include "cartpole/core/error.h"
#include "cartpole/core/utf8.h"
#include "cartpole/core/tape.h"
#include "cartpole/core/number_format.h"
#include "cartpole/config/yaml_reader.h"
#include "cartpole/core/text.h"
#include "cartpole/model/urdf_loader.h"

namespace cartpole {
namespace fs = std::filesystem;

namespace {

// One step of a --set key path: a mapping key ("plant") or a list index ("[2]").
struct KeyPart {
  bool is_index = false;
  std::string name;   // the key, or the index as written ("[2]")
  size_t index = 0;   // SIZE_MAX when the digits overflow: no list has that entry
};

// Splits "a.b[2].c" into {a, b, [2], c}; `fail` throws for a malformed path (empty keys, an index
// that is not a whole number, brackets that do not pair).
template <typename Fail>
std::vector<KeyPart> split_key_path(const std::string& key, const Fail& fail) {
  std::vector<KeyPart> parts;
  bool need_name = true;  // at the start and after '.'
  size_t i = 0;
  while (i < key.size()) {
    const char c = key[i];
    if (c == '[') {
      if (parts.empty()) fail("the key path starts with an index; the top level is a mapping of keys");
      if (need_name) fail("empty key name before '[' in the key path");
      const size_t close = key.find(']', i);
      if (close == std::string::npos) fail("'[' without a closing ']' in the key path");
      const std::string digits = key.substr(i + 1, close - i - 1);
      if (digits.empty()) fail("empty index []: expected a list index such as [0]");
      if (!std::all_of(digits.begin(), digits.end(), [](char d) { return d >= '0' && d <= '9'; })) {
        fail("index [" + digits + "] is not a whole number >= 0");
      }
      KeyPart part{true, "[" + digits + "]", 0};
      for (char d : digits) {
        const size_t digit = static_cast<size_t>(d - '0');
        if (part.index > (SIZE_MAX - digit) / 10) {
          part.index = SIZE_MAX;
          break;
        }
        part.index = part.index * 10 + digit;
      }
      parts.push_back(part);
      i = close + 1;
      if (i < key.size() && key[i] != '.' && key[i] != '[') {
        fail("expected '.' or '[' after '" + key.substr(0, i) + "' in the key path");
      }
      need_name = false;
    } else if (c == '.') {
      if (need_name) fail("empty key name in the key path");
      need_name = true;
      ++i;
    } else if (c == ']') {
      fail("']' without an opening '[' in the key path");
    } else {
      const size_t stop = std::min(key.find_first_of(".[]", i), key.size());
      parts.push_back({false, key.substr(i, stop - i), 0});
      i = stop;
      need_name = false;
    }
  }
  if (need_name) fail("empty key name in the key path");
  return parts;
}

// Applies one --set override "key.path=value" to the tree; returns the normalized key path.
// Every malformed override is an Error naming it as "--set <assignment>".
std::string apply_override(YAML::Node root, const std::string& file, const std::string& assignment) {
  const auto fail = [&](const std::string& message) {
    throw Error(file + ": --set " + assignment + ": " + message);
  };
  if (const std::optional<size_t> bad = first_invalid_utf8(assignment)) {
    fail("not UTF-8 text: byte " + std::to_string(*bad + 1) + " of the override");
  }
  const size_t eq = assignment.find('=');
  if (eq == std::string::npos) fail("expected key.path=value, got no '='");
  if (eq == 0) fail("expected key.path=value, got an empty key path");
  const std::string key = assignment.substr(0, eq);
  const std::string text = assignment.substr(eq + 1);
  // An empty value would load as null, which a scenario reads as "not given": the key would fall
  // back to its default without a word. Say so instead.
  if (text.find_first_not_of(" \t") == std::string::npos) {
    fail("expected key.path=value, got an empty value (for an empty string write " + key + "=\"\")");
  }
  YAML::Node value;
  try {
    value = YAML::Load(text);
  } catch (const YAML::Exception&) {
    value = YAML::Node(text);  // not YAML: take it as a plain string
  }
  if (const std::optional<DuplicateKey> d = find_duplicate_key(value, file + ": --set " + assignment)) {
    fail("duplicate key '" + d->key + "' in the value");
  }
  const std::vector<KeyPart> parts = split_key_path(key, fail);
  // Nodes are kept by copy construction: assigning one YAML::Node to another would overwrite the
  // node it refers to.
  std::vector<YAML::Node> chain{root};
  std::string path;  // normalized, up to the parent
  for (size_t i = 0; i < parts.size(); ++i) {
    YAML::Node parent = chain.back();
    const KeyPart& part = parts[i];
    const bool last = i + 1 == parts.size();
    const bool absent = !parent.IsDefined() || parent.IsNull();
    if (part.is_index) {
      if (parent.IsMap()) fail(path + " is a mapping of keys, not a list: " + part.name + " cannot select an entry");
      if (absent) fail("there is no list " + path + " to select entry " + part.name + " from");
      if (!parent.IsSequence()) fail(path + " is a value (" + describe_yaml(parent) + "), not a list");
      if (part.index >= parent.size()) {
        fail("there is no entry " + part.name + " to set: " + path + " has " + std::to_string(parent.size()) +
             (parent.size() == 1 ? " entry" : " entries"));
      }
      if (last) {
        parent[part.index] = value;
        break;
      }
      chain.push_back(parent[part.index]);
    } else {
      if (parent.IsSequence()) {
        fail(path + " is a list: select an entry by index, e.g. " + path + "[0]." + part.name);
      }
      if (!absent && !parent.IsMap()) {
        fail(path + " is a value (" + describe_yaml(parent) + "), not a mapping: '" + part.name +
             "' cannot be set inside it");
      }
      if (last) {
        parent[part.name] = value;
        break;
      }
      if (!parent[part.name].IsDefined() || parent[part.name].IsNull()) {
        // A missing mapping is created; a missing list is not (there is no entry to set).
        if (parts[i + 1].is_index) {
          fail("there is no entry " + parts[i + 1].name + " to set: " + (path.empty() ? "" : path + ".") + part.name +
               " is not in the scenario");
        }
        parent[part.name] = YAML::Node(YAML::NodeType::Map);
      }
      chain.push_back(parent[part.name]);
    }
    path += (path.empty() || part.is_index) ? part.name : "." + part.name;
  }
  std::string normalized;
  for (const KeyPart& part : parts) {
    normalized += (normalized.empty() || part.is_index) ? part.name : "." + part.name;
  }
  return normalized;
}

// A number that must also be finite (Domain admits .inf, which means "unlimited" for some keys).
double finite_number(YamlReader& r, const std::string& key, double default_value, Domain domain,
                     const std::string& unit) {
  const double v = r.number(key, default_value, domain, unit);
  if (!std::isfinite(v)) r.fail(key, "expected a finite number [" + unit + "], got '" + (v > 0 ? ".inf" : "-.inf") + "'");
  return v;
}

// Sensor ranges (README "Scenarios"): the full scale of each channel bounds its noise_std, |bias|
// and resolution; an encoder has at most 2^32 counts per revolution.
constexpr double kXFullScale = 100.0;          // m
constexpr double kXDotFullScale = 100.0;       // m/s
constexpr double kThetaFullScale = 2.0 * M_PI; // rad: one revolution
constexpr double kThetaDotFullScale = 1000.0;  // rad/s
constexpr long long kMaxCountsPerRevolution = 4294967296LL;
constexpr double kMaxFilterTimeConstant = 10.0;  // s

// Whether `value` is a whole number of steps of `dt`, to within rounding of the decimal input.
bool whole_steps(double value, double dt) {
  const double steps = value / dt;
  return std::abs(steps - std::round(steps)) <= 1e-9 * std::max(1.0, steps);
}

// The two whole-step values either side of `value`, for a message: "0.03 or 0.031".
std::string nearest_whole_steps(double value, double dt) {
  const double steps = value / dt;
  return format_double(std::floor(steps) * dt) + " or " + format_double(std::ceil(steps) * dt);
}

// A sensor setting in [low, high]: beyond its channel's full scale a setting models no sensor (a
// noise of 1e308 m turns the sensed state into inf); README "Scenarios" lists the ranges.
double sensor_setting(YamlReader& r, const std::string& key, double default_value, double low, double high,
                      const std::string& unit, const std::string& why) {
  const double v = finite_number(r, key, default_value, low < 0.0 ? Domain::any : Domain::non_negative, unit);
  if (v < low || v > high) {
    r.fail(key, "expected " + format_double(low) + " to " + format_double(high) + " [" + unit + "] (" + why +
                    "), got " + format_double(v));
  }
  return v;
}

// The full scale of a channel, in its unit: the bound of its noise, bias and resolution.
double sensor_full_scale(bool velocity, bool angular) {
  if (angular) return velocity ? kThetaDotFullScale : kThetaFullScale;
  return velocity ? kXDotFullScale : kXFullScale;
}

SensorChannelConfig read_channel(YamlReader r, bool velocity, bool angular, double duration, double dt) {
  SensorChannelConfig c;
  const std::string unit = angular ? (velocity ? "rad/s" : "rad") : (velocity ? "m/s" : "m");
  const double scale = sensor_full_scale(velocity, angular);
  const std::string within_scale =
      "the channel's full scale is " +
      (angular && !velocity ? std::string("one revolution, 2π rad") : format_double(scale) + " " + unit);
  c.noise_std = sensor_setting(r, "noise_std", c.noise_std, 0.0, scale, unit, within_scale);
  c.bias = sensor_setting(r, "bias", c.bias, -scale, scale, unit, within_scale);
  const bool counts_given = angular && !velocity && r.has("counts_per_revolution");
  if (counts_given) {
    const long long counts = r.integer("counts_per_revolution", std::nullopt, 1, kMaxCountsPerRevolution);
    c.resolution = 2.0 * M_PI / static_cast<double>(counts);
  }
  const double from_counts = c.resolution;
  c.resolution = sensor_setting(r, "resolution", c.resolution, 0.0, scale, unit + " per count", within_scale);
  // Both given: the same quantization twice (a resolved scenario writes both, equal), or two that
  // disagree, of which one would silently win.
  if (counts_given && c.resolution != from_counts) {
    r.fail("resolution", format_double(c.resolution) + " " + unit + " disagrees with counts_per_revolution (" +
                             format_double(from_counts) + " " + unit + " per count): give one of the two");
  }
  c.delay = finite_number(r, "delay", c.delay, Domain::non_negative, "s");
  if (c.delay >= duration) {
    r.fail("delay", "a delay of " + format_double(c.delay) + " s is not shorter than the run (duration = " +
                        format_double(duration) + " s): the channel would only ever report the initial state");
  }
  if (!whole_steps(c.delay, dt)) {
    // The delay line delays by whole physics steps; rounding silently would simulate another rig.
    const double steps = c.delay / dt;
    r.fail("delay", "a delay of " + format_double(c.delay) + " s is not a whole number of physics steps of plant.dt = " +
                        format_double(dt) + " s (" + format_double(steps) + " steps): use " +
                        nearest_whole_steps(c.delay, dt) + " s, or a shorter plant.dt");
  }
  c.rate_hz = finite_number(r, "rate_hz", c.rate_hz, Domain::non_negative, "Hz");
  // A channel samples at most once per physics step (observe() runs once per step).
  if (c.rate_hz * dt > 1.0 + 1e-9) {
    r.fail("rate_hz", "expected 0 to " + format_double(1.0 / dt) + " [Hz] (a channel samples at most once per "
                      "physics step of plant.dt = " + format_double(dt) + " s), got " + format_double(c.rate_hz));
  }
  if (velocity) {
    c.source = r.choice("source", {"measured", "finite_difference"}, "measured") == "measured"
                   ? VelocitySource::measured
                   : VelocitySource::finite_difference;
    c.filter_time_constant = sensor_setting(r, "filter_time_constant", c.filter_time_constant, 0.0,
                                            kMaxFilterTimeConstant, "s",
                                            "a slower filter than that reports no velocity but a long average");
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

// A disturbance that could only act after the run has ended is a mistake, not a no-op, when the
// file gives both its time and the duration. A run shortened with --set duration cuts the schedule
// instead: windows past the end are dropped from the schedule and from the resolved scenario, so
// that the run directory's scenario.yaml reloads and reproduces the run. An impulse has no
// schedule to cut: one past the end is an error either way.
void fit_schedule_to_run(const YamlReader& entry, DisturbanceSpec& spec, YAML::Node resolved, double duration,
                         bool shortened_on_command_line) {
  const std::string end = " s, at or after the end of the run (duration = " + format_double(duration) + " s" +
                          (shortened_on_command_line ? ", from --set duration" : "") + "), so it would never act";
  if (!disturbance_registry().get(spec.kind, entry.where("kind")).scheduled) {
    const YAML::Node time = static_cast<const YAML::Node&>(resolved)["time"];  // const: adds no key
    if (time.IsDefined() && time.IsScalar() && time.as<double>() >= duration) entry.fail("time", "delivered at " + time.Scalar() + end);
    return;
  }
  std::vector<Schedule::Window>& windows = spec.schedule.windows;
  if (!shortened_on_command_line) {
    if (entry.has("pulse_train") && windows.empty()) {
      entry.fail("pulse_train", "the first pulse starts at " + resolved["pulse_train"]["start"].Scalar() + end);
    }
    for (size_t i = 0; i < windows.size(); ++i) {
      if (windows[i].start >= duration) {
        entry.fail("windows[" + std::to_string(i) + "]", "the window [" + format_double(windows[i].start) + ", " +
                                                             format_double(windows[i].end) + "] starts at " +
                                                             format_double(windows[i].start) + end);
      }
    }
    return;
  }
  const bool from_pulse_train = entry.has("pulse_train");
  if (from_pulse_train && !windows.empty()) return;  // reloads to the same expansion
  if (!from_pulse_train && !entry.has("windows")) return;  // always: true
  windows.erase(std::remove_if(windows.begin(), windows.end(),
                               [&](const Schedule::Window& w) { return w.start >= duration; }),
                windows.end());
  YAML::Node kept(YAML::NodeType::Sequence);
  for (const Schedule::Window& w : windows) {
    YAML::Node pair(YAML::NodeType::Sequence);
    pair.SetStyle(YAML::EmitterStyle::Flow);
    pair.push_back(format_double(w.start));
    pair.push_back(format_double(w.end));
    kept.push_back(pair);
  }
  if (from_pulse_train) resolved.remove("pulse_train");
  resolved["windows"] = kept;
}

// A scheduled disturbance switches only at the start of a physics step (it acts over the step
// [t_k, t_k + dt) when t_k is in a window): a window edge between two steps would silently move to
// the next step, and a window between two steps would never act. Windows that overlap are one
// window written twice. So windows are whole steps and apart. (An empty list stays valid: it is
// how the resolved scenario of a run shortened with --set duration writes a schedule cut to nothing.)
void require_schedule_on_steps(const YamlReader& entry, const YAML::Node& node, const DisturbanceSpec& spec,
                               double dt) {
  if (!disturbance_registry().get(spec.kind, entry.where("kind")).scheduled || spec.schedule.always) return;
  if (entry.has("pulse_train")) {
    const YAML::Node train = node["pulse_train"];
    for (const char* key : {"start", "period", "width"}) {
      if (!train[key].IsDefined() || train[key].IsNull()) continue;
      const double value = train[key].as<double>();
      if (!whole_steps(value, dt)) {
        entry.fail("pulse_train", std::string(key) + " = " + format_double(value) +
                                      " s is not a whole number of physics steps of plant.dt = " + format_double(dt) +
                                      " s (a disturbance switches only at a step's start): use " + nearest_whole_steps(value, dt) +
                                      " s, or a shorter plant.dt");
      }
    }
    return;
  }
  const std::vector<Schedule::Window>& windows = spec.schedule.windows;
  for (size_t i = 0; i < windows.size(); ++i) {
    const Schedule::Window& w = windows[i];
    const std::string key = "windows[" + std::to_string(i) + "]";
    const std::string text = "[" + format_double(w.start) + ", " + format_double(w.end) + "]";
    for (const double edge : {w.start, w.end}) {
      if (whole_steps(edge, dt)) continue;
      const double from = std::ceil(w.start / dt - 1e-9) * dt, to = std::ceil(w.end / dt - 1e-9) * dt;
      const long long steps = std::llround((to - from) / dt);
      entry.fail(key, "the window " + text + ": " + format_double(edge) +
                          " s is not a whole number of physics steps of plant.dt = " + format_double(dt) +
                          " s; a disturbance switches only at a step's start, so it would " +
                          (steps > 0 ? "act over [" + format_double(from) + ", " + format_double(to) + ")" : "never act") +
                          ": use " + nearest_whole_steps(edge, dt) + " s, or a shorter plant.dt");
    }
    for (size_t j = 0; j < i; ++j) {
      if (w.start < windows[j].end && windows[j].start < w.end) {
        entry.fail(key, "the window " + text + " overlaps windows[" + std::to_string(j) + "] [" +
                            format_double(windows[j].start) + ", " + format_double(windows[j].end) +
                            "]: a disturbance is on or off, so the overlap would act once; merge the two");
      }
    }
  }
}

// A pulse train is expanded into its windows when the entry is read: bound the number of pulses
// by the run's physics steps first (a pulse per step is the most a run can show), so that a tiny
// period or a huge count is an error, not an exhausted memory or a count that wraps.
void require_pulse_train_fits(const YamlReader& entry, const YAML::Node& node, double duration, double dt) {
  const YAML::Node train = node["pulse_train"];
  if (!train.IsDefined() || !train.IsMap()) return;  // read_disturbance reports what is wrong with it
  double start = 0.0;
  double period = 0.0;
  long long count = 0;
  try {
    if (train["start"].IsDefined() && !train["start"].IsNull()) start = train["start"].as<double>();
    period = train["period"].as<double>();
    if (train["count"].IsDefined() && !train["count"].IsNull()) count = train["count"].as<long long>();
  } catch (const YAML::Exception&) {
    return;
  }
  if (!(period > 0.0) || !(start >= 0.0) || count < 0) return;
  const double steps = std::round(duration / dt);
  const double pulses = count > 0 ? static_cast<double>(count) : std::ceil((duration - start) / period);
  if (pulses > steps) {
    std::ostringstream msg;
    msg << std::fixed << std::setprecision(0) << "a pulse train of " << pulses << " pulses"
        << (count > 0 ? "" : " (period " + format_double(period) + " s over the run)") << " is more than the run's "
        << steps << " physics steps: lengthen the period or give a smaller count";
    entry.fail("pulse_train", msg.str());
  }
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


// A number that must be finite, read only when given (the caller checks has()).
double given_finite_number(YamlReader& r, const std::string& key, Domain domain, const std::string& unit) {
  const double v = r.number(key, std::nullopt, domain, unit);
  if (!std::isfinite(v)) {
    r.fail(key, "expected a finite number [" + unit + "], got '" + (v > 0 ? ".inf" : "-.inf") + "'");
  }
  return v;
}

// model_overrides: {links: {<link>: {mass, com, inertia: {ixx ...}}}, joints: {<joint>: {damping,
// friction}}}. Reads and records; apply_model_overrides() validates against the model.
ModelOverrides read_model_overrides(YamlReader& root) {
  ModelOverrides overrides;
  overrides.where = root.where("model_overrides");
  YamlReader section = root.mapping("model_overrides");
  section.require_known_keys({"links", "joints"});
  if (section.has("links")) {
    YamlReader links = section.mapping("links");
    for (const auto& entry : links.take_remaining()) {
      const std::string& name = entry.first;
      YamlReader l = links.mapping(name);
      l.require_known_keys({"mass", "com", "inertia"});
      LinkOverride o;
      o.link = name;
      o.where = links.where(name);
      if (l.has("mass")) {
        o.mass = given_finite_number(l, "mass", Domain::non_negative, "kg");
        o.mass_where = l.where("mass");
      }
      if (l.has("com")) {
        o.com = l.vector3("com", std::nullopt, "m");
        o.com_where = l.where("com");
      }
      if (l.has("inertia")) {
        YamlReader inertia = l.mapping("inertia");
        const std::vector<std::string> entries = {"ixx", "ixy", "ixz", "iyy", "iyz", "izz"};
        inertia.require_known_keys(entries);
        for (const std::string& key : entries) {
          if (!inertia.has(key)) continue;
          o.inertia.push_back({key, given_finite_number(inertia, key, Domain::any, "kg m^2"), inertia.where(key)});
        }
        if (o.inertia.empty()) l.fail("inertia", "expected at least one of ixx, ixy, ixz, iyy, iyz, izz");
      }
      if (!o.mass && !o.com && o.inertia.empty()) links.fail(name, "expected at least one of mass, com, inertia");
      overrides.links.push_back(o);
    }
  }
  if (section.has("joints")) {
    YamlReader joints = section.mapping("joints");
    for (const auto& entry : joints.take_remaining()) {
      const std::string& name = entry.first;
      YamlReader j = joints.mapping(name);
      j.require_known_keys({"damping", "friction"});
      JointOverride o;
      o.joint = name;
      o.where = joints.where(name);
      if (j.has("damping")) {
        o.damping = given_finite_number(j, "damping", Domain::non_negative, "N s/m or N m s/rad");
        o.damping_where = j.where("damping");
      }
      if (j.has("friction")) {
        o.friction = given_finite_number(j, "friction", Domain::non_negative, "N or N m");
        o.friction_where = j.where("friction");
      }
      if (!o.damping && !o.friction) joints.fail(name, "expected at least one of damping, friction");
      overrides.joints.push_back(o);
    }
  }
  if (overrides.empty()) root.fail("model_overrides", "expected links and/or joints to override, got none");
  return overrides;
}

// The nominal of a model-based controller: controller.nominal (values, urdf, a recorded source)
// and the flat keys controller.cart_mass etc. (the same values, for scenarios written before the
// block), resolved by resolve_controller_nominal(). The resolved scenario states the nominal used
// as controller.nominal {source, the five values}, which reloads to the same nominal and source.
NominalReport read_controller_nominal(YamlReader& c, YAML::Node resolved_controller, const ModelDescription& model,
                                      double gravity, const std::string& scenario_path) {
  NominalRequest request;
  request.where = c.where("nominal");
  std::vector<std::string> flat_keys;
  for (const NominalParameter& p : nominal_parameters()) {
    if (!c.has(p.name)) continue;
    request.values.push_back({p.name, given_finite_number(c, p.name, Domain::any, p.unit), c.where(p.name)});
    flat_keys.push_back(p.name);
  }
  if (c.has("nominal")) {
    YamlReader n = c.mapping("nominal");
    std::vector<std::string> known = {"urdf", "source"};
    for (const NominalParameter& p : nominal_parameters()) known.push_back(p.name);
    n.require_known_keys(known);
    if (n.has("urdf")) {
      const std::string urdf = n.text("urdf", std::nullopt);
      const fs::path given = fs::path(urdf).is_absolute() ? fs::path(urdf) : fs::path(scenario_path).parent_path() / urdf;
      std::error_code lookup;
      if (!fs::is_regular_file(fs::status(given, lookup))) {
        n.fail("urdf", "nominal URDF not found: '" + given.string() + "' (paths are relative to the scenario file)");
      }
      const fs::path absolute = fs::absolute(given, lookup);
      if (lookup) n.fail("urdf", "cannot resolve '" + given.string() + "': " + lookup.message());
      request.urdf = absolute.lexically_normal().string();
      request.urdf_where = n.where("urdf");
    }
    if (n.has("source")) {
      request.recorded_source = n.text("source", std::nullopt);
      request.source_where = n.where("source");
    }
    for (const NominalParameter& p : nominal_parameters()) {
      if (!n.has(p.name)) continue;
      for (const NominalRequest::Value& v : request.values) {
        if (v.name == p.name) {
          n.fail(p.name, "also given as " + v.where.substr(v.where.rfind(": ") + 2) + " (" +
                             v.where.substr(0, v.where.rfind(": ")) + "): give it once, preferably here");
        }
      }
      request.values.push_back({p.name, given_finite_number(n, p.name, Domain::any, p.unit), n.where(p.name)});
    }
  }
  NominalReport report = resolve_controller_nominal(model, gravity, request);
  YAML::Node stated(YAML::NodeType::Map);
  stated["source"] = report.source;
  for (const NominalParameter& p : nominal_parameters()) stated[p.name] = format_double(report.nominal.*p.member);
  c.set_resolved("nominal", stated);
  for (const std::string& key : flat_keys) resolved_controller.remove(key);
  return report;
}
}  // namespace

size_t tape_bytes_per_step(size_t disturbance_columns, size_t controller_channels) {
  return sizeof(double) + sizeof(JointState) + sizeof(SensedState) + 2 * sizeof(double) + sizeof(unsigned char) +
         sizeof(JointLoads) +
         sizeof(double) * (disturbance_columns + controller_channels);
}

namespace {

// A count in full below 1e15, where every digit means something, in scientific notation above
// (a 1e-300 s step is 1e+301 steps, not three hundred digits).
std::string count_text(double value, int decimals = 0) {
  std::ostringstream out;
  if (std::abs(value) < 1e15) {
    out << std::fixed << std::setprecision(decimals) << value;
  } else {
    out << std::setprecision(4) << value;
  }
  return out.str();
}

// package_paths: directories that hold ROS-style packages, for package:// mesh references (only
// the video reads meshes). A list (or one string), each relative to the scenario file's directory,
// each an existing directory; resolved to absolute paths.
std::vector<std::string> read_package_paths(YamlReader& r, const std::string& scenario_path) {
  const YAML::Node node = r.raw("package_paths");
  std::vector<std::string> paths;
  if (!node.IsDefined() || node.IsNull()) {
    r.set_resolved("package_paths", YAML::Node(YAML::NodeType::Sequence));
    return paths;
  }
  std::vector<YAML::Node> entries;
  if (node.IsScalar()) {
    entries.push_back(node);
  } else if (node.IsSequence()) {
    for (const YAML::Node& entry : node) entries.push_back(entry);
  } else {
    r.fail("package_paths", "expected a directory or a list of directories, got " + describe_yaml(node));
  }
  YAML::Node resolved(YAML::NodeType::Sequence);
  for (const YAML::Node& entry : entries) {
    if (!entry.IsScalar() || entry.Scalar().empty()) {
      r.fail("package_paths", "expected directory names, got " + describe_yaml(entry));
    }
    const fs::path given(entry.Scalar());
    const fs::path directory = given.is_absolute() ? given : fs::path(scenario_path).parent_path() / given;
    std::error_code error;
    if (!fs::is_directory(directory, error)) {
      r.fail("package_paths", "'" + entry.Scalar() + "' is not a directory (looked for " +
                                  directory.lexically_normal().string() + ")");
    }
    paths.push_back(fs::absolute(directory).lexically_normal().string());
    resolved.push_back(paths.back());
  }
  r.set_resolved("package_paths", resolved);
  return paths;
}

// Where the run starts must be a state it can run from: a start past the fall angle or off the
// track ends the run at t = 0 (as `fell` or `track_limit`, which reads as the controller's doing),
// and a pole joint's limits the closed-form plant does not enforce would part it from the model.
struct StartWhere {
  std::string x, theta, fall_angle;
};

void require_start_inside_limits(const Scenario& s, const StartWhere& where) {
  const double theta = s.initial_state.theta, x = s.initial_state.x;
  if (std::abs(theta) > s.fall_angle) {
    throw Error(where.theta + ": " + format_double(theta) + " rad is beyond termination.fall_angle = " +
                format_double(s.fall_angle) + " rad: the run would end 'fell' at t = 0");
  }
  const Joint& cart = s.model.cart_joint_description();
  if (cart.limits) {
    // The simulator's test (track_limit when x is within track_margin of an end).
    const double lower = s.model.track_lower() + s.track_margin, upper = s.model.track_upper() - s.track_margin;
    if (!(x > lower && x < upper)) {
      throw Error(where.x + ": " + format_double(x) + " m is off the track: the cart joint '" + cart.name +
                  "' allows " + format_double(cart.limits->lower) + " to " + format_double(cart.limits->upper) +
                  " m, less termination.track_margin = " + format_double(s.track_margin) +
                  " m at each end: the run would end 'track_limit' at t = 0");
    }
  }
  const Joint& pole = s.model.pole_joint_description();
  if (pole.type != JointType::revolute || !pole.limits) return;
  const double lower = pole.limits->lower, upper = pole.limits->upper;
  const double q = s.model.pole_angle.joint_angle(theta);
  const std::string limits = "the pole joint '" + pole.name + "' allows joint angles " + format_double(lower) +
                             " to " + format_double(upper) + " rad";
  if (q < lower || q > upper) {
    throw Error(where.theta + ": " + format_double(theta) + " rad is the joint angle " + format_double(q) +
                " rad, outside the joint's limits: " + limits);
  }
  // The joint angles the run can visit before it ends as fell: theta in [-fall_angle, fall_angle].
  const double q_a = s.model.pole_angle.joint_angle(-s.fall_angle), q_b = s.model.pole_angle.joint_angle(s.fall_angle);
  const bool reaches_a_stop = std::min(q_a, q_b) < lower || std::max(q_a, q_b) > upper;
  if (reaches_a_stop && s.engine == "analytic") {
    throw Error(where.fall_angle + ": with fall_angle = " + format_double(s.fall_angle) +
                " rad the pole can reach its stops (" + limits +
                "), which the analytic engine does not enforce: lower the fall angle to within the limits, make "
                "the joint continuous, or use engine: bullet");
  }
}

}  // namespace

Scenario load_scenario(const std::string& path, const std::vector<std::string>& overrides) {
  auto source = std::make_shared<YamlSource>();
  source->file = path;
  YAML::Node root = load_yaml_mapping_file(path, "scenario");
  for (const std::string& assignment : overrides) {
    source->command_line_keys.insert(apply_override(root, path, assignment));
  }

  Scenario s;
  s.file = path;
  s.resolved = YAML::Node(YAML::NodeType::Map);
  YamlReader r(root, "", source, s.resolved);
  r.require_known_keys({"name", "description", "model", "package_paths", "cart_joint", "pole_joint", "model_overrides", "plant", "gravity",
                        "initial_state", "duration", "seed", "controller", "sensors", "actuator",
                        "disturbances", "termination", "metrics", "outputs"});
  s.name = r.text("name", fs::path(path).stem().string());
  s.description = r.text("description", s.description);

  const std::string model = r.text("model", std::nullopt);
  const fs::path model_path = fs::path(model).is_absolute() ? fs::path(model) : fs::path(path).parent_path() / model;
  // The error_code overloads: a path the file system cannot even look up (a name too long, a
  // component that is not a directory) is bad input, not an exception.
  std::error_code lookup;
  const fs::file_status status = fs::status(model_path, lookup);
  if (lookup && lookup != std::errc::no_such_file_or_directory) {
    r.fail("model", "cannot look up '" + model_path.string() + "': " + lookup.message());
  }
  if (!fs::is_regular_file(status)) {
    r.fail("model", "model file not found: '" + model_path.string() + "' (paths are relative to the scenario file)");
  }
  const fs::path absolute_model = fs::absolute(model_path, lookup);
  if (lookup) r.fail("model", "cannot resolve '" + model_path.string() + "': " + lookup.message());
  s.model_path = absolute_model.lexically_normal().string();
  s.resolved["model"] = s.model_path;
  s.outputs.video.package_paths = read_package_paths(r, path);
  s.cart_joint = r.text("cart_joint", s.cart_joint);
  s.pole_joint = r.text("pole_joint", s.pole_joint);
  try {
    s.model = load_model(s.model_path, {s.cart_joint, s.pole_joint});
  } catch (const Error& e) {
    throw Error(r.where("model") + ": " + e.what());
  }
  if (r.has("model_overrides")) {
    s.model_overrides = read_model_overrides(r);
    s.model_override_changes = apply_model_overrides(s.model, s.model_overrides);
  } else {
    r.raw("model_overrides");  // "model_overrides:" with nothing: none
  }

  std::string dt_where;  // "file:line: plant.dt", for checks against the duration
  {
    YamlReader p = r.mapping("plant");
    const EngineRegistry& engines = engine_registry();
    s.engine = p.choice("engine", engines.names(), s.engine);
    const PlantEngine& engine = engines.get(s.engine, p.where("engine"));
    s.dt = p.number("dt", s.dt, Domain::positive, "s");
    dt_where = p.where("dt");
    if (!(s.dt >= kMinPhysicsStep && s.dt <= kMaxPhysicsStep)) {
      p.fail("dt", "expected a physics step from 1e-09 to 1 s, got " + format_double(s.dt));
    }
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
  if (!std::isfinite(s.gravity)) r.fail("gravity", "expected a finite non-negative number [m/s^2], got '.inf'");
  StartWhere start_where;
  {
    YamlReader q = r.mapping("initial_state");
    start_where.x = q.where("x");
    start_where.theta = q.where("theta");
    s.initial_state.x = q.number("x", s.initial_state.x, Domain::any, "m");
    if (!std::isfinite(s.initial_state.x)) q.fail("x", "expected a finite number [m], got infinity");
    s.initial_state.x_dot = q.number("x_dot", s.initial_state.x_dot, Domain::any, "m/s");
    if (!std::isfinite(s.initial_state.x_dot)) q.fail("x_dot", "expected a finite number [m/s], got infinity");
    s.initial_state.theta = q.number("theta", s.initial_state.theta, Domain::any, "rad");
    if (!std::isfinite(s.initial_state.theta)) q.fail("theta", "expected a finite number [rad], got infinity");
    s.initial_state.theta_dot = q.number("theta_dot", s.initial_state.theta_dot, Domain::any, "rad/s");
    if (!std::isfinite(s.initial_state.theta_dot)) q.fail("theta_dot", "expected a finite number [rad/s], got infinity");
    q.finish();
  }
  s.duration = r.number("duration", std::nullopt, Domain::positive, "s");
  if (!std::isfinite(s.duration)) r.fail("duration", "expected a finite positive number [s], got '.inf'");
  // Where an error about the run's length points: plant.dt when only it came from --set, else duration.
  const auto length_where = [&] {
    const bool dt_from_command_line = source->command_line_keys.count("plant.dt") != 0 &&
                                      source->command_line_keys.count("duration") == 0;
    return dt_from_command_line ? dt_where : r.where("duration");
  };
  if (s.dt <= s.duration && !whole_steps(s.duration, s.dt)) {
    // Steps are counted, not accumulated: a duration between two steps would silently end at one.
    const double steps = s.duration / s.dt;
    throw Error(length_where() + ": duration = " + format_double(s.duration) +
                " s is not a whole number of physics steps of plant.dt = " + format_double(s.dt) + " s (" +
                format_double(steps) + " steps): use " + nearest_whole_steps(s.duration, s.dt) + " s");
  }
  if (s.dt > s.duration) {
    throw Error(dt_where + ": the physics step " + format_double(s.dt) + " s is longer than the run (duration = " +
                format_double(s.duration) + " s)");
  }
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
    const ControllerType& type = registry.get(s.controller_type, c.where("type"));
    ControllerContext context;
    if (type.uses_nominal) {
      s.nominal = read_controller_nominal(c, s.resolved["controller"], s.model, s.gravity, path);
      context.nominal = s.nominal.nominal;
    } else if (c.has("nominal") && std::none_of(type.fields.begin(), type.fields.end(),
                                                 [](const FieldInfo& f) { return f.name == "nominal"; })) {
      std::vector<std::string> model_based;
      for (const ControllerType& t : registry.entries()) {
        if (t.uses_nominal) model_based.push_back(t.name);
      }
      c.fail("nominal", "controller type '" + s.controller_type + "' designs on no nominal model; controller.nominal " +
                            "applies to " + join(model_based, ", "));
    }
    std::vector<ControllerParameter> parameters;
    for (const auto& [key, node] : c.take_remaining()) {
      if (node.IsMap()) c.fail(key, "expected a value, got a mapping");
      parameters.push_back({key, scalar_text(node), c.where(key)});
    }
    context.control_period = 1.0 / s.control_rate_hz;
    context.plant = nominal_from_model(s.model, s.gravity);
    context.scenario_file = path;
    context.scenario_directory = fs::absolute(fs::path(path)).parent_path().string();
    s.controller = type.configure(parameters, context);
    for (const auto& [name, value] : s.controller->resolved_fields()) c.set_resolved(name, YAML::Node(value));
    c.finish();
  }
  {
    YamlReader sensors = r.mapping("sensors");
    s.sensors.x = read_channel(sensors.mapping("x"), false, false, s.duration, s.dt);
    s.sensors.x_dot = read_channel(sensors.mapping("x_dot"), true, false, s.duration, s.dt);
    s.sensors.theta = read_channel(sensors.mapping("theta"), false, true, s.duration, s.dt);
    s.sensors.theta_dot = read_channel(sensors.mapping("theta_dot"), true, true, s.duration, s.dt);
    sensors.finish();
  }
  {
    YamlReader a = r.mapping("actuator");
    // The cart joint's <limit effort> is the actuator's force limit unless the scenario sets one
    // (effort 0, which urdfdom also gives for a missing attribute, means none).
    const Joint& cart_joint = s.model.cart_joint_description();
    if (cart_joint.limits && cart_joint.limits->effort > 0.0 && std::isfinite(cart_joint.limits->effort)) {
      s.actuator.force_limit = cart_joint.limits->effort;
    }
    s.actuator.force_limit = a.number("force_limit", s.actuator.force_limit, Domain::positive, "N");
    s.actuator.rate_limit = a.number("rate_limit", s.actuator.rate_limit, Domain::positive, "N/s");
    s.actuator.gain = a.number("gain", s.actuator.gain, Domain::non_negative, "1");
    a.finish();
  }
  {
    std::vector<YamlReader> entries = r.sequence_of_mappings("disturbances");
    for (size_t i = 0; i < entries.size(); ++i) {
      require_pulse_train_fits(entries[i], static_cast<const YAML::Node&>(root)["disturbances"][i], s.duration, s.dt);
      s.disturbances.push_back(read_disturbance(entries[i], i, s.duration));
      require_schedule_on_steps(entries[i], static_cast<const YAML::Node&>(root)["disturbances"][i],
                                s.disturbances.back(), s.dt);
      fit_schedule_to_run(entries[i], s.disturbances.back(), s.resolved["disturbances"][i], s.duration,
                          source->command_line_keys.count("duration") != 0);
      for (size_t j = 0; j < i; ++j) {
        if (s.disturbances[j].label == s.disturbances[i].label) {
          entries[i].fail("label", "'" + s.disturbances[i].label + "' is already the label of disturbances[" +
                                       std::to_string(j) + "] (each names its own telemetry column)");
        }
      }
    }
  }
  {
    YamlReader t = r.mapping("termination");
    s.fall_angle = t.number("fall_angle", s.fall_angle, Domain::positive, "rad");
    s.track_margin = t.number("track_margin", s.track_margin, Domain::non_negative, "m");
    start_where.fall_angle = t.where("fall_angle");
    t.finish();
  }
  require_start_inside_limits(s, start_where);
  {
    YamlReader m = r.mapping("metrics");
    s.metrics.settling_band = m.number("settling_band", s.metrics.settling_band, Domain::positive, "rad");
    m.finish();
  }
  {
    YamlReader o = r.mapping("outputs");
    constexpr long long kMaxInt = std::numeric_limits<int>::max();
    s.outputs.telemetry_decimation =
        static_cast<int>(o.integer("telemetry_decimation", s.outputs.telemetry_decimation, 1, kMaxInt));
    s.outputs.streaming = o.choice("streaming", {"auto", "always", "never"}, s.outputs.streaming);
    YamlReader v = o.mapping("video");
    VideoSettings& video = s.outputs.video;
    video.enabled = v.boolean("enabled", video.enabled);
    video.format = v.choice("format", {"mp4", "png"}, video.format);
    video.fps = v.number("fps", video.fps, Domain::positive, "Hz");
    // Bounded here only so that the cast cannot wrap; the renderer checks its own size range.
    video.width = static_cast<int>(v.integer("width", video.width, 1, kMaxInt));
    video.height = static_cast<int>(v.integer("height", video.height, 1, kMaxInt));
    video.camera = v.choice("camera", {"follow", "fixed"}, video.camera);
    video.fov_deg = v.number("fov_deg", video.fov_deg, Domain::positive, "deg");
    video.distance = v.number("distance", video.distance, Domain::positive, "m");
    video.crf = static_cast<int>(v.integer("crf", video.crf, 0, 51));  // x264's range
    video.preset = v.text("preset", video.preset);
    // Checked whether or not this run makes a video: the run directory's scenario.yaml must be
    // one that `cartpole render` takes.
    if (const std::optional<VideoSettingsProblem> problem = find_video_settings_problem(video)) {
      v.fail(problem->field, problem->message);
    }
    v.finish();
    o.finish();
  }
  {
    // The tape of a run: in memory up to kStreamAboveTapeBytes (plots and video need it), streamed
    // to disk in chunks beyond (outputs.streaming: auto), so memory does not grow with duration.
    // In memory, a tape that cannot fit is refused before anything is allocated (disturbance
    // schedules included), rather than exhausting memory or overflowing a step count.
    const YAML::Node listed = root["disturbances"];
    const size_t disturbance_columns = listed.IsSequence() ? listed.size() : 0;
    const size_t bytes_per_step =
        tape_bytes_per_step(disturbance_columns, s.controller->make()->channel_names().size());
    const double steps = std::round(s.duration / s.dt);
    const double bytes = (steps + 1.0) * static_cast<double>(bytes_per_step);  // rows: steps + the end state
    if (!(steps <= static_cast<double>(kMaxRunSteps))) {
      // Streamed, memory is no bound; time and disk are: a run of more steps would compute for days.
      throw Error(length_where() + ": duration = " + format_double(s.duration) +
                  " s at plant.dt = " + format_double(s.dt) + " s is " + count_text(steps) +
                  " physics steps, more than the " + count_text(static_cast<double>(kMaxRunSteps)) +
                  " a run may take (11.6 days simulated at 1 ms): shorten the duration or lengthen plant.dt");
    }
    s.tape_bytes = bytes;
    s.stream_tape = s.outputs.streaming == "always" ||
                    (s.outputs.streaming == "auto" && bytes > static_cast<double>(kStreamAboveTapeBytes));
    if (!s.stream_tape && !(bytes <= static_cast<double>(kMaxTapeBytes))) {
      std::ostringstream msg;
      msg << "duration = " << format_double(s.duration) << " s at plant.dt = " << format_double(s.dt) << " s is "
          << count_text(steps) << " physics steps; the tape would need "
          << count_text(bytes / (1024.0 * 1024.0 * 1024.0), 1) << " GiB (" << bytes_per_step
          << " bytes per step), more than the " << kMaxTapeBytes / (1024 * 1024 * 1024)
          << " GiB bound on a run's tape in memory (outputs.streaming: never): shorten the duration, lengthen "
             "plant.dt, or let the run stream (outputs.streaming: auto)";
      throw Error(length_where() + ": " + msg.str());
    }
  }
  r.finish();
  return s;
}

}  // namespace cartpole
