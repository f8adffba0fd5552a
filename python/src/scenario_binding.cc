// cartpole.compile() and cartpole.Scenario.
#include <pybind11/stl.h>
#include <yaml-cpp/yaml.h>

#include <cmath>

#include "cartpole/controllers/config_field.h"
#include "src/io/model_conventions_json.h"
#include "src/io/run_report.h"
#include "python/src/bindings.h"
#include "python/src/scenario_core.h"

namespace py = pybind11;

namespace cartpole {
namespace {

void emit_value(YAML::Emitter& out, const py::handle& value, const std::string& key) {
  if (py::isinstance<py::bool_>(value)) {
    out << (value.cast<bool>() ? "true" : "false");
  } else if (py::isinstance<py::int_>(value)) {
    out << std::string(py::str(value));
  } else if (py::isinstance<py::float_>(value)) {
    const double number = value.cast<double>();
    // Non-finite values go through, as the YAML spelling, for the loader to refuse by name.
    out << (std::isnan(number) ? std::string(".nan") : std::isinf(number) ? std::string(number > 0 ? ".inf" : "-.inf")
                                                                           : format_real(number));
  } else if (py::isinstance<py::str>(value)) {
    out << YAML::DoubleQuoted << value.cast<std::string>();
  } else if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    out << YAML::Flow << YAML::BeginSeq;
    for (const py::handle item : value) emit_value(out, item, key);
    out << YAML::EndSeq;
  } else if (py::isinstance<py::dict>(value)) {
    out << YAML::Flow << YAML::BeginMap;
    for (const auto& [k, v] : py::reinterpret_borrow<py::dict>(value)) {
      if (!py::isinstance<py::str>(k)) throw py::type_error("overrides['" + key + "']: keys must be str, got " + std::string(py::repr(k)));
      out << YAML::Key << k.cast<std::string>() << YAML::Value;
      emit_value(out, v, key);
    }
    out << YAML::EndMap;
  } else {
    throw py::type_error("overrides['" + key + "']: expected str, bool, int, float, list or dict, got " +
                         std::string(py::str(py::type::handle_of(value).attr("__name__"))) + " " +
                         std::string(py::repr(value)));
  }
}

py::object json_to_python(const nlohmann::ordered_json& document) {
  return py::module_::import("json").attr("loads")(json_text(document));
}

py::dict model_summary(const ModelDescription& model) {
  py::dict summary;
  summary["name"] = model.name;
  summary["urdf"] = model.source_path;
  summary["cart_joint"] = model.cart_joint_description().name;
  summary["pole_joint"] = model.joints.at(static_cast<size_t>(model.pole_joint)).name;
  summary["cart_mass"] = model.cart_body.mass;
  summary["pole_mass"] = model.pole_body.mass;
  summary["pole_com"] = std::vector<double>(model.pole_body.com.data(), model.pole_body.com.data() + 3);
  std::vector<std::vector<double>> inertia;
  for (int r = 0; r < 3; ++r) inertia.push_back({model.pole_body.inertia_com(r, 0), model.pole_body.inertia_com(r, 1), model.pole_body.inertia_com(r, 2)});
  summary["pole_inertia_com"] = inertia;
  summary["track_lower"] = model.track_lower();
  summary["track_upper"] = model.track_upper();
  return summary;
}

const Scenario& of(const CompiledScenario& compiled) { return compiled.scenario(); }

// A resolved YAML section as Python values: mappings as dicts, sequences as lists, scalars as
// int or float where they are numbers, else str.
py::object python_of(const YAML::Node& node) {
  if (node.IsMap()) {
    py::dict out;
    for (const auto& entry : node) out[py::str(entry.first.Scalar())] = python_of(entry.second);
    return out;
  }
  if (node.IsSequence()) {
    py::list out;
    for (const auto& item : node) out.append(python_of(item));
    return out;
  }
  const std::string& text = node.Scalar();
  for (const auto& parse : {"int", "float"}) {
    try {
      return py::module_::import("builtins").attr(parse)(text);
    } catch (const py::error_already_set&) {
    }
  }
  return py::str(text);
}

}  // namespace

std::string yaml_text_of(const py::handle& value, const std::string& key) {
  YAML::Emitter out;
  emit_value(out, value, key);
  return out.c_str();
}

void bind_scenario(py::module_& m) {
  py::class_<CompiledScenario>(m, "Scenario",
                               "An immutable compiled scenario: the file read, overrides applied, every field validated and "
                               "resolved (defaults included). Made by cartpole.compile(); run by cartpole.run(), stepped by "
                               "cartpole.Simulation, wrapped by cartpole.gym.CartPoleEnv.")
      .def_property_readonly("name", [](const CompiledScenario& c) { return of(c).name; }, "the scenario's name")
      .def_property_readonly("description", [](const CompiledScenario& c) { return of(c).description; },
                             "the scenario's description")
      .def_property_readonly("file", [](const CompiledScenario& c) { return of(c).file; }, "the scenario file as given")
      .def_property_readonly("overrides", [](const CompiledScenario& c) { return c.overrides(); },
                             "the overrides applied, as 'dotted.key=value' strings (the CLI's --set)")
      .def_property_readonly("resolved_yaml", [](const CompiledScenario& c) { return c.resolved_yaml(); }, "every field, defaults included, as YAML: what a run directory's scenario.yaml holds")
      .def_property_readonly("seed", [](const CompiledScenario& c) { return of(c).seed; },
                             "the seed of the sensors' noise (and of every random draw of the run)")
      .def_property_readonly("duration", [](const CompiledScenario& c) { return of(c).duration; }, "s")
      .def_property_readonly("dt", [](const CompiledScenario& c) { return of(c).dt; }, "physics step [s]")
      .def_property_readonly("control_rate_hz", [](const CompiledScenario& c) { return of(c).control_rate_hz; },
                             "Hz: how often the controller is updated (controller.rate_hz)")
      .def_property_readonly("control_period", [](const CompiledScenario& c) { return of(c).dt * of(c).control_steps; },
                             "s: control_steps physics steps")
      .def_property_readonly("controller_type", [](const CompiledScenario& c) { return of(c).controller_type; },
                             "the scenario's own controller (controller.type)")
      .def_property_readonly("gravity", [](const CompiledScenario& c) { return of(c).gravity; }, "m/s^2, along -z")
      .def_property_readonly("controller", [](const CompiledScenario& c) { return python_of(of(c).resolved["controller"]); },
                             "the resolved controller section (every registered field of its type, defaults included; "
                             "a model-based one's nominal) as a dict")
      .def_property_readonly("engine", [](const CompiledScenario& c) { return of(c).engine; },
                             "the physics engine (plant.engine): 'bullet' or 'analytic'")
      .def_property_readonly("fall_angle", [](const CompiledScenario& c) { return of(c).fall_angle; },
                             "rad: |theta| beyond it ends a run as 'fell'")
      .def_property_readonly("track_margin", [](const CompiledScenario& c) { return of(c).track_margin; }, "m")
      .def_property_readonly("force_limit", [](const CompiledScenario& c) { return of(c).actuator.force_limit; },
                             "N: the actuator's saturation (inf: none)")
      .def_property_readonly("model", [](const CompiledScenario& c) { return model_summary(of(c).model); },
                             "the model as the run sees it (model_overrides applied): name, URDF, joints, masses, "
                             "pole COM and inertia, track limits")
      .def_property_readonly("conventions", [](const CompiledScenario& c) {
            nlohmann::ordered_json json;
            record_model_conventions(of(c).model, json);
            return json_to_python(json);
          }, "how x and theta are defined for this model and its joint dynamics, as run.json states them")
      .def("__repr__", [](const CompiledScenario& c) {
        return "<cartpole.Scenario '" + of(c).name + "' from " + of(c).file + ">";
      });

  m.def("compile",
        [](const std::string& path, const py::dict& overrides) {
          std::vector<std::string> texts;
          for (const auto& [key, value] : overrides) {
            if (!py::isinstance<py::str>(key)) {
              throw py::type_error("overrides: keys are dotted field names (str), got " + std::string(py::repr(key)));
            }
            const std::string name = key.cast<std::string>();
            texts.push_back(name + "=" + yaml_text_of(value, name));
          }
          return compile_scenario_file(path, texts);
        },
        py::arg("path"), py::arg("overrides") = py::dict(),
        R"(compile(path, overrides={}) -> Scenario

Reads the scenario file at `path`, applies `overrides` (dotted field names to values, as the
CLI's --set: {"controller.kp_theta": 40.0, "duration": 2.0}), validates every field and resolves
the defaults. Raises cartpole.Error naming the file, the field, what was expected and what was
found.)");
}

}  // namespace cartpole
