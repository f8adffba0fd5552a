// The controller section: the type, the control rate (whole physics steps), the nominal plant of
// a model-based type, and the type's own fields, validated by its table into a recipe.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "src/core/number_format.h"
#include "cartpole/core/name_lists.h"
#include "src/scenario/scenario_sections.h"
#include "src/scenario/scenario_source.h"

namespace cartpole {
namespace fs = std::filesystem;
namespace {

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


// The nominal of a model-based controller: controller.nominal (values, urdf, a recorded source)
// and the flat keys controller.cart_mass etc. (the same values, for scenarios written before the
// block), resolved by resolve_controller_nominal(). The resolved scenario states the nominal used
// as controller.nominal {source, the five values}, which reloads to the same nominal and source.
NominalReport read_controller_nominal(YamlReader& c, YAML::Node resolved_controller, const ModelDescription& model,
                                      double gravity, const std::string& scenario_path, const ScenarioSource& source) {
  NominalRequest request;
  request.where = c.location("nominal");
  std::vector<std::string> flat_keys;
  for (const NominalParameter& p : nominal_parameters()) {
    if (!c.has(p.name)) continue;
    request.values.push_back({p.name, given_finite_number(c, p.name, Domain::any, p.unit), c.location(p.name)});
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
      request.urdf_where = n.location("urdf");
      request.load_urdf = [&source](const std::string& file) { return source.model(file, {}); };
    }
    if (n.has("source")) {
      request.recorded_source = n.text("source", std::nullopt);
      request.source_where = n.location("source");
    }
    for (const NominalParameter& p : nominal_parameters()) {
      if (!n.has(p.name)) continue;
      for (const NominalRequest::Value& v : request.values) {
        if (v.name == p.name) {
          n.fail(p.name, "also given as " + v.where.key + " (" + v.where.with_key("").text() +
                             "): give it once, preferably here");
        }
      }
      request.values.push_back({p.name, given_finite_number(n, p.name, Domain::any, p.unit), n.location(p.name)});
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

void read_controller_section(YamlReader& root, Scenario& s, const ScenarioSource& source) {
  YamlReader c = root.mapping("controller");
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
    s.nominal = read_controller_nominal(c, s.resolved["controller"], s.model, s.gravity, s.file, source);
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
    parameters.push_back({key, scalar_text(node), c.where(key), c.location(key)});
  }
  context.control_period = 1.0 / s.control_rate_hz;
  context.plant = nominal_from_model(s.model, s.gravity);
  context.scenario_file = s.file;
  context.scenario_directory = fs::absolute(fs::path(s.file)).parent_path().string();
  s.controller = type.configure(parameters, context);
  for (const auto& [name, value] : s.controller->resolved_fields()) c.set_resolved(name, YAML::Node(value));
  c.finish();
}

}  // namespace cartpole
