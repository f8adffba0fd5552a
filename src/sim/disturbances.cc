#include "src/sim/disturbances.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

#include "cartpole/core/error.h"
#include "src/core/number_format.h"
#include "src/plant/analytic_plant.h"

namespace cartpole {
namespace {

Schedule read_schedule(YamlReader& r, double duration) {
  Schedule s;
  const int given = (r.has("windows") ? 1 : 0) + (r.has("pulse_train") ? 1 : 0) + (r.has("always") ? 1 : 0);
  if (given != 1) {
    r.fail("windows", "expected exactly one schedule: windows: [[start, end], ...], pulse_train: {...} "
                      "or always: true; got " + std::to_string(given));
  }
  if (r.has("always")) {
    s.always = r.boolean("always", std::nullopt);
    if (!s.always) r.fail("always", "expected true (omit the disturbance to turn it off), got false");
    return s;
  }
  if (r.has("pulse_train")) {
    YamlReader p = r.mapping("pulse_train");
    const double start = p.number("start", 0.0, Domain::non_negative, "s");
    const double period = p.number("period", std::nullopt, Domain::positive, "s");
    const double width = p.number("width", std::nullopt, Domain::positive, "s");
    const long long count = p.integer("count", 0, 0);
    if (width > period) p.fail("width", "pulse width must not exceed the period");
    p.finish();
    return Schedule::pulse_train(start, period, width, static_cast<int>(count), duration);
  }
  const YAML::Node windows = r.raw("windows");
  if (!windows.IsSequence()) r.fail("windows", "expected a list of [start, end] pairs, got " + describe_yaml(windows));
  YAML::Node resolved(YAML::NodeType::Sequence);
  for (size_t i = 0; i < windows.size(); ++i) {
    const YAML::Node w = windows[i];
    const std::string entry = "windows[" + std::to_string(i) + "]";
    if (!w.IsSequence() || w.size() != 2) {
      r.fail(entry, "expected [start, end] in seconds, got " + describe_yaml(w));
    }
    Schedule::Window window;
    try {
      window.start = w[0].as<double>();
      window.end = w[1].as<double>();
    } catch (const YAML::Exception&) {
      r.fail(entry, "expected [start, end] in seconds, got [" + w[0].Scalar() + ", " + w[1].Scalar() + "]");
    }
    if (!(window.start >= 0.0) || !(window.end > window.start) || !std::isfinite(window.end)) {
      r.fail(entry, "expected 0 <= start < end, got [" + w[0].Scalar() + ", " + w[1].Scalar() + "]");
    }
    s.windows.push_back(window);
    YAML::Node out(YAML::NodeType::Sequence);
    out.SetStyle(YAML::EmitterStyle::Flow);
    out.push_back(format_double(window.start));
    out.push_back(format_double(window.end));
    resolved.push_back(out);
  }
  r.set_resolved("windows", resolved);
  return s;
}

}  // namespace

DisturbanceSpec read_disturbance(YamlReader r, size_t index, double duration) {
  DisturbanceSpec spec;
  const DisturbanceRegistry& registry = disturbance_registry();
  spec.kind = r.choice("kind", registry.names(), std::nullopt);
  const DisturbanceKind& kind = registry.get(spec.kind, r.where("kind"));
  spec.label = r.text("label", spec.kind + std::to_string(index));
  // The label becomes a telemetry column name (dist_<label>): a comma, quote or newline would
  // break the CSV that render and plot read back.
  const bool plain = !spec.label.empty() && std::all_of(spec.label.begin(), spec.label.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-' || c == '.';
  });
  if (!plain) r.fail("label", "expected letters, digits, '_', '-' or '.' (it names the telemetry column dist_<label>), got '" +
                                  spec.label + "'");
  spec.unit = kind.unit;
  spec.recipe = kind.read(r);
  if (kind.scheduled) spec.schedule = read_schedule(r, duration);
  r.finish();
  return spec;
}

DisturbanceSpec parse_disturbance(const std::string& yaml, const std::string& origin, double duration) {
  auto source = std::make_shared<YamlSource>();
  source->file = origin;
  YAML::Node node;
  try {
    node = YAML::Load(yaml);
  } catch (const YAML::ParserException& e) {
    throw Error(origin + ": malformed YAML: " + e.msg);
  }
  return read_disturbance(YamlReader(node, "disturbances[0]", source, YAML::Node(YAML::NodeType::Map)), 0, duration);
}

Disturbances::Disturbances(const std::vector<DisturbanceSpec>& specs, const ModelDescription& model,
                           const Eigen::Vector3d& gravity_W) {
  AnalyticPlantConfig config;
  config.gravity_W = gravity_W;
  AnalyticPlant reference(model, config);
  // A pole torque tau adds (M^-1)_22 tau to theta_ddot, so phi corresponds to tau = phi/(M^-1)_22
  // at theta = 0 (docs/controller.md: tau = phi m l² (4/3 - m/(M+m)) = phi/19.09 for Table 1).
  const Eigen::Matrix2d M_inv = reference.mass_matrix(JointState{}).inverse();
  torque_per_unit_phi_ = 1.0 / M_inv(1, 1);
  const DisturbanceBinding binding{model, reference.geometry().a_W, reference.geometry().e_W, torque_per_unit_phi_};
  for (const DisturbanceSpec& spec : specs) {
    applied_.push_back(spec.recipe->bind(binding, spec.schedule));
    labels_.push_back(spec.label);
    units_.push_back(spec.unit);
    schedules_.push_back(spec.schedule);
  }
}

void Disturbances::apply(double t, double dt, PlantInput& input, std::vector<double>& magnitudes) const {
  magnitudes.assign(applied_.size(), 0.0);
  for (size_t i = 0; i < applied_.size(); ++i) {
    if (applied_[i]->active(t, dt)) magnitudes[i] = applied_[i]->apply(dt, input);
  }
}

std::vector<std::string> Disturbances::column_names() const {
  std::vector<std::string> names;
  for (size_t i = 0; i < labels_.size(); ++i) names.push_back(disturbance_column_name(labels_[i], units_[i]));
  return names;
}

std::string disturbance_column_name(const std::string& label, const std::string& unit) {
  return "dist_" + label + " [" + unit + "]";
}

std::vector<DisturbanceDrawing> Disturbances::drawings() const {
  std::vector<DisturbanceDrawing> out;
  for (size_t i = 0; i < applied_.size(); ++i) {
    DisturbanceDrawing drawing = applied_[i]->drawing();
    drawing.label = labels_[i];
    out.push_back(drawing);
  }
  return out;
}

}  // namespace cartpole
