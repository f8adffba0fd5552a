#include "controllers/plugin/plugin_controller.h"

#include "cartpole/core/registry.h"

#include <cmath>
#include <filesystem>
#include <optional>
#include <utility>

#include "cartpole/controllers/config_field.h"
#include "cartpole/core/error.h"

namespace cartpole {
namespace {

std::string plugin_label(const PluginLibrary& library) { return "controller plugin '" + library.path() + "'"; }

class PluginRecipe final : public ControllerRecipe {
 public:
  PluginRecipe(std::shared_ptr<const PluginLibrary> library, std::vector<ControllerParameter> parameters,
               double control_period, std::string where)
      : library_(std::move(library)),
        parameters_(std::move(parameters)),
        control_period_(control_period),
        where_(std::move(where)) {}

  std::unique_ptr<Controller> make() const override {
    return std::make_unique<PluginController>(library_, parameters_, control_period_, where_);
  }

  std::vector<std::pair<std::string, std::string>> resolved_fields() const override {
    std::vector<std::pair<std::string, std::string>> out = {{"library", library_->path()}};
    for (const ControllerParameter& p : parameters_) out.emplace_back(p.name, p.text);
    return out;
  }

  std::vector<std::string> input_files() const override { return {library_->path()}; }

 private:
  std::shared_ptr<const PluginLibrary> library_;
  std::vector<ControllerParameter> parameters_;  // the plugin's own, `library` excluded
  double control_period_;
  std::string where_;  // of the `library` key
};

}  // namespace

void PluginController::log(void* host_context, const char* message) noexcept {
  std::string& buffer = *static_cast<std::string*>(host_context);
  if (!buffer.empty()) buffer += "; ";
  buffer += message != nullptr ? message : "(null message)";
}

std::string PluginController::logged() const { return log_.empty() ? "(the plugin logged no message)" : log_; }

PluginController::PluginController(std::shared_ptr<const PluginLibrary> library,
                                   const std::vector<ControllerParameter>& parameters, double control_period,
                                   const std::string& where)
    : library_(std::move(library)) {
  const PluginEntryPoints& plugin = library_->entry_points();
  const std::string prefix = (where.empty() ? "" : where + ": ") + plugin_label(*library_);
  std::vector<const char*> keys;
  std::vector<const char*> values;
  for (const ControllerParameter& p : parameters) {
    keys.push_back(p.name.c_str());
    values.push_back(p.text.c_str());
  }
  size_t rejected = CARTPOLE_PLUGIN_NO_PARAMETER;
  log_.clear();
  if (plugin.create(keys.data(), values.data(), parameters.size(), control_period, &PluginController::log, &log_,
                    &instance_, &rejected) != CARTPOLE_PLUGIN_OK) {
    instance_ = nullptr;  // never destroy what a failed create() may have left there
    if (rejected < parameters.size()) {
      const ControllerParameter& p = parameters[rejected];
      throw Error((p.where.empty() ? "parameter '" + p.name + "'" : p.where) + ": rejected by " +
                  plugin_label(*library_) + ": " + logged());
    }
    throw Error(prefix + ": create() failed: " + logged());
  }
  if (instance_ == nullptr) throw Error(prefix + ": create() returned OK but no instance");

  // From here on a throw must destroy the instance: the destructor does not run for a
  // constructor that throws.
  try {
    size_t count = 0;
    log_.clear();
    if (plugin.channel_count(instance_, &count) != CARTPOLE_PLUGIN_OK) {
      throw Error(prefix + ": channel_count() failed: " + logged());
    }
    for (size_t i = 0; i < count; ++i) {
      const char* name = nullptr;
      log_.clear();
      if (plugin.channel_name(instance_, i, &name) != CARTPOLE_PLUGIN_OK || name == nullptr) {
        throw Error(prefix + ": channel_name(" + std::to_string(i) + ") failed: " + logged());
      }
      const std::string channel = name;
      if (!is_snake_case_ascii(channel)) {
        throw Error(prefix + ": channel " + std::to_string(i) + " is named '" + channel +
                    "'; channel names must be snake_case ASCII (a-z, 0-9, _, starting with a letter)");
      }
      for (const std::string& earlier : channel_names_) {
        if (earlier == channel) throw Error(prefix + ": channel name '" + channel + "' appears twice");
      }
      channel_names_.push_back(channel);
    }
  } catch (...) {
    plugin.destroy(instance_);
    throw;
  }
  channel_values_.assign(channel_names_.size(), 0.0);
}

PluginController::~PluginController() { library_->entry_points().destroy(instance_); }

void PluginController::reset() {
  log_.clear();
  reset_failure_.clear();
  if (library_->entry_points().reset(instance_) != CARTPOLE_PLUGIN_OK) {
    reset_failure_ = "reset() reported an error: " + logged();
  }
  channel_values_.assign(channel_names_.size(), 0.0);
}

double PluginController::update(const SensedState& sensed) {
  const PluginEntryPoints& plugin = library_->entry_points();
  auto fault = [&](const std::string& what) {
    return ControllerFault(plugin_label(*library_) + " at t = " + format_real(sensed.t) + " s: " + what);
  };
  if (!reset_failure_.empty()) throw fault(reset_failure_);
  const cartpole_plugin_sensed_state state{sensed.t, sensed.x, sensed.x_dot, sensed.theta, sensed.theta_dot};
  double force = 0.0;
  log_.clear();
  if (plugin.update(instance_, &state, &force) != CARTPOLE_PLUGIN_OK) {
    throw fault("update() reported an error: " + logged());
  }
  if (!std::isfinite(force)) throw fault("update() returned a non-finite force F = " + format_real(force) + " N");
  if (channel_values_.empty()) return force;
  log_.clear();
  if (plugin.channel_values(instance_, channel_values_.data(), channel_values_.size()) != CARTPOLE_PLUGIN_OK) {
    throw fault("channel_values() reported an error: " + logged());
  }
  return force;
}

std::optional<ControllerSnapshot> PluginController::snapshot() const {
  const PluginEntryPoints& plugin = library_->entry_points();
  if (!plugin.can_save_state()) return std::nullopt;
  size_t count = 0;
  log_.clear();
  if (plugin.state_size(instance_, &count) != CARTPOLE_PLUGIN_OK) {
    throw Error(plugin_label(*library_) + ": state_size() failed: " + logged());
  }
  ControllerSnapshot snapshot{type(), std::vector<double>(count)};
  log_.clear();
  if (count > 0 && plugin.save_state(instance_, snapshot.values.data(), count) != CARTPOLE_PLUGIN_OK) {
    throw Error(plugin_label(*library_) + ": save_state() failed: " + logged());
  }
  snapshot.values.insert(snapshot.values.end(), channel_values_.begin(), channel_values_.end());
  return snapshot;
}

void PluginController::restore(const ControllerSnapshot& snapshot) {
  const PluginEntryPoints& plugin = library_->entry_points();
  if (!plugin.can_save_state()) Controller::restore(snapshot);
  size_t count = 0;
  log_.clear();
  if (plugin.state_size(instance_, &count) != CARTPOLE_PLUGIN_OK) {
    throw Error(plugin_label(*library_) + ": state_size() failed: " + logged());
  }
  check_snapshot_shape(snapshot, type(), count + channel_values_.size());
  log_.clear();
  if (count > 0 && plugin.load_state(instance_, snapshot.values.data(), count) != CARTPOLE_PLUGIN_OK) {
    throw Error(plugin_label(*library_) + ": load_state() rejected the saved state: " + logged());
  }
  channel_values_.assign(snapshot.values.begin() + static_cast<std::ptrdiff_t>(count), snapshot.values.end());
}

ControllerType plugin_controller_type() {
  ControllerType type;
  type.name = "plugin";
  type.description = "a controller loaded at run time from a shared library (cartpole/controller_plugin.h)";
  type.fields.push_back({"library", "", std::nullopt,
                         "path of the plugin's shared library, relative to the scenario file; every other key "
                         "is passed to the plugin, which rejects the ones it does not know"});
  type.configure = [](const std::vector<ControllerParameter>& parameters,
                      const ControllerContext& context) -> std::shared_ptr<const ControllerRecipe> {
    const ControllerParameter* library_parameter = nullptr;
    std::vector<ControllerParameter> own;
    for (const ControllerParameter& p : parameters) {
      if (p.name == "library") {
        library_parameter = &p;
      } else {
        own.push_back(p);
      }
    }
    if (library_parameter == nullptr) {
      throw Error(context.scenario_file +
                  ": controller.library: missing; controller type 'plugin' needs the path of the plugin's shared "
                  "library (relative to the scenario file)");
    }
    if (library_parameter->text.empty()) {
      throw Error(library_parameter->where + ": expected the path of a shared library, got an empty value");
    }
    std::filesystem::path path(library_parameter->text);
    if (path.is_relative()) path = std::filesystem::path(context.scenario_directory) / path;
    const std::string resolved = std::filesystem::absolute(path).lexically_normal().string();
    std::shared_ptr<const PluginLibrary> library = PluginLibrary::open(resolved, library_parameter->where);
    // A probe instance now, so the plugin checks its parameters while the scenario loads.
    PluginController probe(library, own, context.control_period, library_parameter->where);
    return std::make_shared<PluginRecipe>(library, std::move(own), context.control_period, library_parameter->where);
  };
  return type;
}

}  // namespace cartpole
