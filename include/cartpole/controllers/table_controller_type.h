// A ControllerType for a controller whose configuration is a struct with a field table
// (config_field.h): the parameters set fields by name, the control period sets the `dt` field if
// the table has one, the constructor validates, and the resolved fields are read back from the
// table. Optional presets replace the defaults before the parameters apply (`controller.preset`).
#pragma once

#include <algorithm>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "cartpole/controllers/config_field.h"
#include "cartpole/controllers/controller_registry.h"
#include "cartpole/core/name_lists.h"
#include "cartpole/core/error.h"

namespace cartpole {

template <class Config>
struct ControllerPreset {
  std::string name;
  Config config;
};

template <class Config, class Impl>
class TableControllerRecipe final : public ControllerRecipe {
 public:
  TableControllerRecipe(Config config, const std::vector<ConfigField<Config>>& fields, std::string preset)
      : config_(std::move(config)), fields_(fields), preset_(std::move(preset)) {}

  std::unique_ptr<Controller> make() const override { return std::make_unique<Impl>(config_); }

  std::vector<std::pair<std::string, std::string>> resolved_fields() const override {
    std::vector<std::pair<std::string, std::string>> out;
    if (!preset_.empty()) out.emplace_back("preset", preset_);
    for (const ConfigField<Config>& field : fields_) {
      if (field.name != "dt") out.emplace_back(field.name, field.get(config_));
    }
    return out;
  }

  const Config& config() const { return config_; }

 private:
  Config config_;
  const std::vector<ConfigField<Config>>& fields_;
  std::string preset_;  // as the scenario named it; empty when not given
};

// The field a model-based controller's nominal plant is published under (ControllerType::fields):
// a mapping the scenario resolves (src/scenario/controller_nominal.h, docs/models.md).
inline FieldInfo nominal_field_info() {
  return {"nominal", "", "model",
          "nominal plant of the design: cart_mass [kg], pole_mass [kg], pole_com_distance [m], "
          "pole_inertia_com [kg m^2], gravity [m/s^2], each from the scenario's model and gravity unless "
          "given here or in a nominal `urdf`; controller.<key> alone is the same as controller.nominal.<key> "
          "(docs/models.md)"};
}

// `fields` must outlive the registry (the controllers' tables are function-local statics).
// `presets`: the first is the default configuration; empty means Config{}.
// `nominal`: for a model-based controller, the member holding its NominalCartPole. The type then
// declares uses_nominal, publishes the `nominal` field, and configure() sets the member from
// ControllerContext::nominal (when set); the nominal is never one of
// `fields` (the scenario resolves it, in one place).
template <class Config, class Impl>
ControllerType table_controller_type(std::string name, std::string description,
                                     const std::vector<ConfigField<Config>>& fields,
                                     std::vector<ControllerPreset<Config>> presets = {},
                                     NominalCartPole Config::*nominal = nullptr) {
  if (presets.empty()) presets.push_back({"", Config{}});
  ControllerType type;
  type.name = name;
  type.description = std::move(description);
  type.uses_nominal = nominal != nullptr;
  if (nominal != nullptr) type.fields.push_back(nominal_field_info());
  if (presets.size() > 1) {
    std::string names;
    for (const auto& preset : presets) names += (names.empty() ? "" : " | ") + preset.name;
    type.fields.push_back({"preset", "", presets.front().name, "starting configuration: " + names});
  }
  bool has_period_field = false;
  for (const ConfigField<Config>& field : fields) {
    if (field.name == "dt") {
      has_period_field = true;
      continue;
    }
    type.fields.push_back({field.name, field.unit, field.get(presets.front().config), field.description});
  }
  // Through a std::function: a null member pointer dereferenced in a dead branch still trips
  // GCC's -Warray-bounds for configs without a nominal.
  std::function<void(Config&, const NominalCartPole&)> set_nominal;
  if (nominal != nullptr) set_nominal = [nominal](Config& c, const NominalCartPole& n) { c.*nominal = n; };
  type.configure = [name, &fields, presets, has_period_field, set_nominal](
                       const std::vector<ControllerParameter>& parameters,
                       const ControllerContext& context) -> std::shared_ptr<const ControllerRecipe> {
    std::vector<std::string> names;
    for (const ConfigField<Config>& field : fields) {
      if (field.name != "dt") names.push_back(field.name);
    }
    Config config = presets.front().config;
    std::string preset_name;
    for (const ControllerParameter& p : parameters) {
      if (p.name != "preset") continue;
      if (presets.size() < 2) throw Error(p.location, "controller type '" + name + "' has no presets");
      std::vector<std::string> preset_names;
      const ControllerPreset<Config>* chosen = nullptr;
      for (const auto& preset : presets) {
        preset_names.push_back(preset.name);
        if (preset.name == p.text) chosen = &preset;
      }
      if (chosen == nullptr) {
        const std::string listed = join(preset_names, " | ");
        throw Error(p.location, "expected " + listed + ", got '" + p.text + "'", did_you_mean_hint(p.text, preset_names));
      }
      config = chosen->config;
      preset_name = p.text;
    }
    for (const ControllerParameter& p : parameters) {
      if (p.name == "preset") continue;
      if (p.name == "dt") {
        throw Error(p.location, "the control period is set by controller.rate_hz, not by a parameter");
      }
      if (std::find(names.begin(), names.end(), p.name) == names.end()) {
        const std::string known = join(names, ", ");
        std::vector<std::string> candidates = names;
        candidates.insert(candidates.end(), {"type", "rate_hz", "preset"});
        throw Error(p.location, "unknown parameter of controller type '" + name + "'", did_you_mean_hint(p.name, candidates),
                    "; known: type, rate_hz, " + known);
      }
      try {
        set_config_field(fields, config, p.name, p.text);
      } catch (const Error& e) {
        // The field's error ("controller.<field>: ...") at the line that set it.
        throw e.at(p.location.with_key(e.location() ? e.location()->key : ""));
      }
    }
    if (has_period_field) set_config_field(fields, config, "dt", format_real(context.control_period));
    if (set_nominal && context.nominal) set_nominal(config, *context.nominal);
    // Validate now, at load time: the constructor checks ranges (and LQR solves its Riccati
    // equation), so a scenario that loads can always build its controller.
    try {
      Impl probe(config);
      // A configuration that is stable or not depending on the plant checks itself against it.
      if constexpr (requires(const Config& c, const NominalCartPole& plant) { c.validate_on_plant(plant); }) {
        if (context.plant) config.validate_on_plant(*context.plant);
      }
    } catch (const Error& e) {
      // The error names a field ("controller.<field>", throw_field_error): point at that field's
      // line when the scenario set it, else say the value is the default.
      for (const ControllerParameter& p : parameters) {
        if (e.location() && e.location()->key == std::string(kControllerFieldPrefix) + p.name) {
          throw e.at(p.location.with_key(e.location()->key));
        }
      }
      throw Error(SourceLocation{context.scenario_file, 0, 0, e.location() ? e.location()->key : "", ""},
                  e.text_after_location() + " (a field the scenario leaves at its default, or a " +
                      "combination of fields; `cartpole list controllers` shows the defaults)");
    }
    return std::make_shared<TableControllerRecipe<Config, Impl>>(config, fields, preset_name);
  };
  return type;
}

}  // namespace cartpole
