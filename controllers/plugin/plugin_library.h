// A controller plugin library (cartpole/controller_plugin.h) loaded with dlopen: its entry points
// resolved and its ABI version checked once, when the scenario is loaded. Shared by the recipe and
// every PluginController made from it, so the library stays mapped while any instance lives.
#pragma once

#include <memory>
#include <string>

#include "cartpole/controller_plugin.h"

namespace cartpole {

struct PluginEntryPoints {
  cartpole_plugin_create_fn create = nullptr;
  cartpole_plugin_reset_fn reset = nullptr;
  cartpole_plugin_update_fn update = nullptr;
  cartpole_plugin_channel_count_fn channel_count = nullptr;
  cartpole_plugin_channel_name_fn channel_name = nullptr;
  cartpole_plugin_channel_values_fn channel_values = nullptr;
  cartpole_plugin_destroy_fn destroy = nullptr;
  // ABI version 2, optional: all set (the plugin can save its run state) or all null.
  cartpole_plugin_state_size_fn state_size = nullptr;
  cartpole_plugin_save_state_fn save_state = nullptr;
  cartpole_plugin_load_state_fn load_state = nullptr;
  bool can_save_state() const { return state_size != nullptr; }
};

class PluginLibrary {
 public:
  // Loads the library at `path` (passed to dlopen as is). Throws cartpole::Error, prefixed with
  // `where` (e.g. "scenario.yaml:12: controller.library"), when it cannot be loaded (with the path
  // and dlerror()), lacks an entry point (named), exports some but not all of the run-state entry
  // points, or was built for an ABI version this host does not load (expected and found).
  static std::shared_ptr<const PluginLibrary> open(const std::string& path, const std::string& where);

  ~PluginLibrary();
  PluginLibrary(const PluginLibrary&) = delete;
  PluginLibrary& operator=(const PluginLibrary&) = delete;

  const std::string& path() const { return path_; }
  const PluginEntryPoints& entry_points() const { return entry_points_; }
  int abi_version() const { return abi_version_; }

 private:
  PluginLibrary(std::string path, void* handle);

  std::string path_;
  void* handle_;  // from dlopen
  PluginEntryPoints entry_points_;
  int abi_version_ = 0;
};

}  // namespace cartpole
