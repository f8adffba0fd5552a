#include "src/scenario/controller_factory.h"

#include "controllers/baselines/lqr_controller.h"
#include "controllers/baselines/pd_controller.h"
#include "controllers/pct_rbfn/pct_rbfn_controller.h"
#include "src/core/error.h"
#include "src/scenario/did_you_mean.h"

namespace cartpole {
namespace {

template <class Config>
Config configure(Config config, const std::vector<ConfigField<Config>>& fields,
                 const std::vector<ControllerParameter>& parameters, double control_period,
                 bool has_period_field, YAML::Node resolved) {
  std::vector<std::string> names;
  for (const auto& field : fields) {
    if (field.name != "dt") names.push_back(field.name);
  }
  for (const ControllerParameter& p : parameters) {
    if (p.name == "preset") continue;
    if (p.name == "dt") {
      throw Error(p.where + ": the control period is set by controller.rate_hz, not by a parameter");
    }
    if (std::find(names.begin(), names.end(), p.name) == names.end()) {
      std::string known;
      for (const std::string& n : names) known += (known.empty() ? "" : ", ") + n;
      std::vector<std::string> candidates = names;
      candidates.insert(candidates.end(), {"type", "rate_hz", "preset"});
      throw Error(p.where + ": unknown parameter" + did_you_mean(p.name, candidates) + "; known: type, rate_hz, " +
                  known);
    }
    try {
      set_config_field(fields, config, p.name, p.text);
    } catch (const Error& e) {
      throw Error(p.where.substr(0, p.where.rfind(": ")) + ": " + e.what());
    }
  }
  if (has_period_field) set_config_field(fields, config, "dt", format_real(control_period));
  for (const auto& field : fields) {
    if (field.name != "dt") resolved[field.name] = field.get(config);
  }
  return config;
}

const ControllerParameter* find_parameter(const std::vector<ControllerParameter>& parameters,
                                          const std::string& name) {
  for (const ControllerParameter& p : parameters) {
    if (p.name == name) return &p;
  }
  return nullptr;
}

// Field tables reject a config only in validate(): rethrow with the scenario file in front.
template <class Make>
auto validated(const Scenario& scenario, Make make) {
  try {
    return make();
  } catch (const ControllerFault&) {
    throw;
  } catch (const Error& e) {
    throw Error(scenario.file + ": " + e.what());
  }
}

}  // namespace

std::unique_ptr<Controller> make_controller(const Scenario& scenario, YAML::Node resolved) {
  const double period = 1.0 / scenario.control_rate_hz;
  const std::string& type = scenario.controller_type;
  const std::vector<ControllerParameter>& params = scenario.controller_parameters;
  const ControllerParameter* preset = find_parameter(params, "preset");
  if (preset != nullptr && type != "pct_rbfn") {
    throw Error(preset->where + ": presets exist only for pct_rbfn");
  }
  if (type == "pct_rbfn") {
    PctRbfnConfig base;
    if (preset != nullptr) {
      if (preset->text == "paper_literal") {
        base = PctRbfnConfig::paper_literal();
      } else if (preset->text != "canonical") {
        throw Error(preset->where + ": expected canonical | paper_literal, got '" + preset->text + "'" +
                    did_you_mean(preset->text, {"canonical", "paper_literal"}));
      }
      resolved["preset"] = preset->text;
    }
    const PctRbfnConfig config = configure(base, pct_rbfn_config_fields(), params, period, true, resolved);
    return validated(scenario, [&] { return std::make_unique<PctRbfnController>(config); });
  }
  if (type == "lqr") {
    const LqrConfig config = configure(LqrConfig{}, lqr_config_fields(), params, period, true, resolved);
    return validated(scenario, [&] { return std::make_unique<LqrController>(config); });
  }
  if (type == "pd") {
    const PdConfig config = configure(PdConfig{}, pd_config_fields(), params, period, false, resolved);
    return validated(scenario, [&] { return std::make_unique<PdController>(config); });
  }
  return nullptr;  // "none"
}

}  // namespace cartpole
