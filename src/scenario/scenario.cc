// The scenario reader: the file's sections in order, each read by its own reader
// (scenario_sections.h) and resolved, defaults included; then the compiled scenario around it.
#include "src/scenario/scenario.h"

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <sstream>

#include "src/config/yaml_reader.h"
#include "src/scenario/section_fields.h"
#include "cartpole/core/error.h"
#include "src/core/number_format.h"
#include "cartpole/scenario/compiled_scenario.h"
#include "cartpole/scenario/run_layout.h"
#include "src/config/yaml_override.h"
#include "src/scenario/scenario_sections.h"
#include "src/scenario/scenario_source.h"

namespace cartpole {
namespace fs = std::filesystem;

Scenario read_scenario(const ScenarioSource& source, const std::vector<std::string>& overrides, RunLayout& layout) {
  const std::string& path = source.file();
  auto source_keys = std::make_shared<YamlSource>();
  source_keys->file = path;
  YAML::Node root = source.document();
  for (const std::string& assignment : overrides) {
    source_keys->command_line_keys.insert(apply_override(root, path, assignment));
  }

  Scenario s;
  s.file = path;
  s.resolved = YAML::Node(YAML::NodeType::Map);
  YamlReader r(root, "", source_keys, s.resolved);
  r.require_known_keys({"name", "description", "model", "package_paths", "cart_joint", "pole_joint", "model_overrides", "plant", "gravity",
                        "initial_state", "duration", "seed", "controller", "sensors", "actuator",
                        "disturbances", "termination", "metrics", "outputs"});
  s.name = r.text("name", fs::path(path).stem().string());
  s.description = r.text("description", s.description);

  const std::string model = r.text("model", std::nullopt);
  const fs::path model_path = fs::path(model).is_absolute() ? fs::path(model) : fs::path(path).parent_path() / model;
  // The error_code overloads: a path the file system cannot even look up (a name too long, a
  // component that is not a directory) is bad input, not an exception.
  std::error_code resolve_error;
  const fs::path absolute_model = fs::absolute(model_path, resolve_error).lexically_normal();
  // A model the source has read already is not looked for again (a derived run reads no file).
  if (resolve_error || !source.has_read_model(absolute_model.string())) {
    std::error_code lookup;
    const fs::file_status status = fs::status(model_path, lookup);
    if (lookup && lookup != std::errc::no_such_file_or_directory) {
      r.fail("model", "cannot look up '" + model_path.string() + "': " + lookup.message());
    }
    if (!fs::is_regular_file(status)) {
      r.fail("model", "model file not found: '" + model_path.string() + "' (paths are relative to the scenario file)");
    }
    if (resolve_error) r.fail("model", "cannot resolve '" + model_path.string() + "': " + resolve_error.message());
  }
  s.model_path = absolute_model.string();
  s.resolved["model"] = s.model_path;
  s.outputs.video.package_paths = read_package_paths(r, path);
  s.cart_joint = r.text("cart_joint", s.cart_joint);
  s.pole_joint = r.text("pole_joint", s.pole_joint);
  try {
    s.model = source.model(s.model_path, {s.cart_joint, s.pole_joint});
  } catch (const Error& e) {
    throw Error(r.location("model"), e.what());
  }
  if (r.has("model_overrides")) {
    s.model_overrides = read_model_overrides(r);
    s.model_override_changes = apply_model_overrides(s.model, s.model_overrides);
  } else {
    r.raw("model_overrides");  // "model_overrides:" with nothing: none
  }

  bool enforces_joint_limits = true;
  std::string dt_where;  // "file:line: plant.dt", for checks against the duration
  {
    YamlReader p = r.mapping("plant");
    const EngineRegistry& engines = engine_registry();
    s.engine = p.choice("engine", engines.names(), s.engine);
    const PlantEngine& engine = engines.get(s.engine, p.where("engine"));
    enforces_joint_limits = engine.enforces_joint_limits;
    s.dt = p.number("dt", s.dt, Domain::positive, "s");
    dt_where = p.where("dt");
    if (!(s.dt >= kMinPhysicsStep && s.dt <= kMaxPhysicsStep)) {
      p.fail("dt", "expected a physics step from 1e-09 to 1 s, got " + format_double(s.dt));
    }
    // The rest of the section is the engine's own settings, named by its field table.
    std::vector<std::string> known = {"engine", "dt"};
    for (const FieldInfo& field : engine.fields) known.push_back(field.name);
    p.require_known_keys(known);
    s.plant = engine.configure(p);
    for (const auto& [name, value] : s.plant->resolved_fields()) p.set_resolved(name, YAML::Node(value));
    p.finish();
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
    const bool dt_from_command_line = source_keys->command_line_keys.count("plant.dt") != 0 &&
                                      source_keys->command_line_keys.count("duration") == 0;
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

  read_controller_section(r, s, source);
  s.sensors = read_sensors_section(r, s.duration, s.dt);
  {
    YamlReader a = r.mapping("actuator");
    // The cart joint's <limit effort> is the actuator's force limit unless the scenario sets one
    // (effort 0, which urdfdom also gives for a missing attribute, means none).
    const Joint& cart_joint = s.model.cart_joint_description();
    if (cart_joint.limits && cart_joint.limits->effort > 0.0 && std::isfinite(cart_joint.limits->effort)) {
      s.actuator.force_limit = cart_joint.limits->effort;
    }
    actuator_fields().read_into(a, s.actuator);
    a.finish();
  }
  s.disturbances = read_disturbances_section(r, static_cast<const YAML::Node&>(root)["disturbances"],
                                             s.resolved["disturbances"], s.duration, s.dt,
                                             source_keys->command_line_keys.count("duration") != 0);
  {
    YamlReader t = r.mapping("termination");
    termination_fields().read_into(t, s);
    start_where.fall_angle = t.where("fall_angle");
    t.finish();
  }
  require_start_inside_limits(s, start_where, enforces_joint_limits);
  {
    YamlReader m = r.mapping("metrics");
    metric_settings_fields().read_into(m, s.metrics);
    m.finish();
  }
  {
    std::vector<std::string> package_paths = std::move(s.outputs.video.package_paths);
    s.outputs = read_outputs_section(r);
    s.outputs.video.package_paths = std::move(package_paths);
  }
  {
    // The tape of a run: in memory up to kStreamAboveTapeBytes (plots and video need it), streamed
    // to disk in chunks beyond (outputs.streaming: auto), so memory does not grow with duration.
    // In memory, a tape that cannot fit is refused before anything is allocated (disturbance
    // schedules included), rather than exhausting memory or overflowing a step count.
    const double steps = std::round(s.duration / s.dt);
    if (!(steps <= static_cast<double>(kMaxRunSteps))) {
      // Streamed, memory is no bound; time and disk are: a run of more steps would compute for days.
      throw Error(length_where() + ": duration = " + format_double(s.duration) +
                  " s at plant.dt = " + format_double(s.dt) + " s is " + count_text(steps) +
                  " physics steps, more than the " + count_text(static_cast<double>(kMaxRunSteps)) +
                  " a run may take (11.6 days simulated at 1 ms): shorten the duration or lengthen plant.dt");
    }
    layout = run_layout(s);
    s.tape_bytes = layout.tape_bytes;
    s.stream_tape = layout.stream_tape;
    if (!s.stream_tape && !(layout.tape_bytes <= static_cast<double>(kMaxTapeBytes))) {
      std::ostringstream msg;
      msg << "duration = " << format_double(s.duration) << " s at plant.dt = " << format_double(s.dt) << " s is "
          << count_text(steps) << " physics steps; the tape would need "
          << count_text(layout.tape_bytes / (1024.0 * 1024.0 * 1024.0), 1) << " GiB (" << layout.bytes_per_step
          << " bytes per step), more than the " << kMaxTapeBytes / (1024 * 1024 * 1024)
          << " GiB bound on a run's tape in memory (outputs.streaming: never): shorten the duration, lengthen "
             "plant.dt, or let the run stream (outputs.streaming: auto)";
      throw Error(length_where() + ": " + msg.str());
    }
  }
  r.finish();
  return s;
}

Scenario load_scenario(const std::string& path, const std::vector<std::string>& overrides) {
  return compile_scenario(path, overrides).scenario();
}

}  // namespace cartpole
