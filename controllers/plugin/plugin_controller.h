// The `plugin` controller type: a Controller backed by one instance of a controller plugin
// (cartpole/controller_plugin.h), so a controller built outside cartpole runs without rebuilding
// it. Scenario: controller: {type: plugin, library: path/to/libmine.so, <its own parameters>...}.
// The library is loaded and a probe instance created when the scenario is loaded, so a missing
// library, a missing symbol, another ABI version or a parameter the plugin rejects is a load error
// naming the scenario's file:line; each run then gets a fresh instance. A failing or non-finite
// update() is a ControllerFault (the run ends `diverged` with the message).
//
// The plugin runs in cartpole's process: a crash in it (a segfault, an abort) ends cartpole too.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cartpole/controller_plugin.h"
#include "cartpole/controllers/controller.h"
#include "cartpole/controllers/controller_registry.h"
#include "controllers/plugin/plugin_library.h"
#include "controllers/plugin/plugin_output.h"

namespace cartpole {

class PluginController final : public Controller {
 public:
  // Creates an instance from the parameters (key = name, value = text). Throws cartpole::Error
  // with the plugin's logged text if create() fails: prefixed with the rejected parameter's
  // `where` when the plugin names one, else with `where` (the library key's location); also if a
  // channel name is not snake_case ASCII or repeats.
  PluginController(std::shared_ptr<const PluginLibrary> library, const std::vector<ControllerParameter>& parameters,
                   double control_period, const std::string& where);
  ~PluginController() override;
  // The plugin holds a pointer to log_ (its logger context): the object must not move.
  PluginController(const PluginController&) = delete;
  PluginController& operator=(const PluginController&) = delete;

  std::string type() const override { return "plugin"; }
  void reset() override;
  double update(const SensedState& sensed) override;
  const std::vector<std::string>& channel_names() const override { return channel_names_; }
  std::vector<double> channel_values() const override { return channel_values_; }
  void write_channel_values(std::vector<double>& out) const override { out = channel_values_; }
  // The plugin's own state (ABI version 2's save_state) and the last channel values; nullopt for a
  // plugin that exports no run-state entry points (a version 1 plugin). snapshot() throws
  // cartpole::Error with the plugin's logged text when a state call fails.
  std::optional<ControllerSnapshot> snapshot() const override;
  void restore(const ControllerSnapshot& snapshot) override;

  const PluginLibrary& library() const { return *library_; }

 private:
  // What the plugin logged during the call that just failed.
  std::string logged() const;
  static void log(void* host_context, const char* message) noexcept;

  // From before create() to after destroy(): the plugin's printing goes to stderr.
  PluginOutputToStderr output_;
  std::shared_ptr<const PluginLibrary> library_;
  cartpole_plugin_instance* instance_ = nullptr;
  mutable std::string log_;   // text logged during the current call (const calls log too)
  std::string reset_failure_; // reset() cannot end a run; the next update() reports this
  std::vector<std::string> channel_names_;
  std::vector<double> channel_values_;  // of the most recent update
};

// The registry entry (controllers/builtin_controllers.cc).
ControllerType plugin_controller_type();

}  // namespace cartpole
