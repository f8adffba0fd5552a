// The disturbances section: each entry is read by its kind (src/sim/disturbances.cc); here its
// schedule is held to whole physics steps and to the run's length.
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "src/core/number_format.h"
#include "cartpole/core/schedule.h"
#include "cartpole/sim/disturbance_registry.h"
#include "src/scenario/scenario_sections.h"

namespace cartpole {
namespace {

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

}  // namespace

std::vector<DisturbanceSpec> read_disturbances_section(YamlReader& root, const YAML::Node& listed,
                                                       YAML::Node resolved, double duration, double dt,
                                                       bool duration_from_command_line) {
  std::vector<DisturbanceSpec> specs;
  std::vector<YamlReader> entries = root.sequence_of_mappings("disturbances");
  for (size_t i = 0; i < entries.size(); ++i) {
    require_pulse_train_fits(entries[i], listed[i], duration, dt);
    specs.push_back(read_disturbance(entries[i], i, duration));
    require_schedule_on_steps(entries[i], listed[i], specs.back(), dt);
    fit_schedule_to_run(entries[i], specs.back(), resolved[i], duration, duration_from_command_line);
    for (size_t j = 0; j < i; ++j) {
      if (specs[j].label == specs[i].label) {
        entries[i].fail("label", "'" + specs[i].label + "' is already the label of disturbances[" +
                                     std::to_string(j) + "] (each names its own telemetry column)");
      }
    }
  }
  return specs;
}

}  // namespace cartpole
