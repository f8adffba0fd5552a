#include "controllers/plugin/plugin_library.h"

// dlopen/dlsym: a system header of the controllers library (the include boundary allows it
// for this purpose only).
#include <dlfcn.h>

#include <cstdint>
#include <cstring>
#include <string>
#include <utility>

#include "controllers/plugin/plugin_output.h"
#include "cartpole/core/error.h"

namespace cartpole {
namespace {

std::string last_dl_error() {
  const char* text = dlerror();
  return text != nullptr ? text : "no reason given by the dynamic loader";
}

// dlsym gives an object pointer; the entry points are functions. memcpy is the conversion that
// every compiler accepts without a cast warning.
template <class Function>
Function resolve(void* handle, const char* symbol, const std::string& path, const std::string& where) {
  dlerror();  // clear, so a failure below is this lookup's
  void* address = dlsym(handle, symbol);
  if (address == nullptr) {
    throw Error(where + ": controller plugin '" + path + "' is missing the symbol '" + symbol +
                "' (every function of cartpole/controller_plugin.h must be exported with C linkage): " +
                last_dl_error());
  }
  static_assert(sizeof(Function) == sizeof(void*), "function and object pointers differ in size");
  Function function;
  std::memcpy(&function, &address, sizeof function);
  return function;
}

}  // namespace

PluginLibrary::PluginLibrary(std::string path, void* handle) : path_(std::move(path)), handle_(handle) {}

PluginLibrary::~PluginLibrary() {
  const PluginOutputToStderr output;  // the library's destructors may print
  dlclose(handle_);
}

std::shared_ptr<const PluginLibrary> PluginLibrary::open(const std::string& path, const std::string& where) {
  // RTLD_NOW: a plugin with an unresolved dependency fails here, not in the middle of a run.
  // RTLD_LOCAL: two plugins may export the same entry-point names.
  // The library's constructors and its abi_version() may print.
  const PluginOutputToStderr output;
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    throw Error(where + ": cannot load controller plugin library '" + path + "': " + last_dl_error());
  }
  std::shared_ptr<PluginLibrary> library(new PluginLibrary(path, handle));  // dlclose on any throw below

  // The version first: a plugin of another ABI may not have this ABI's other symbols.
  const auto abi_version = resolve<cartpole_plugin_abi_version_fn>(handle, "cartpole_plugin_abi_version", path, where);
  const std::int32_t found = abi_version();
  if (found < CARTPOLE_PLUGIN_OLDEST_ABI_VERSION || found > CARTPOLE_PLUGIN_ABI_VERSION) {
    throw Error(where + ": controller plugin '" + path + "' was built for plugin ABI version " +
                std::to_string(found) + ", expected version " + std::to_string(CARTPOLE_PLUGIN_OLDEST_ABI_VERSION) +
                " to " + std::to_string(CARTPOLE_PLUGIN_ABI_VERSION) +
                " (rebuild it against this cartpole's cartpole/controller_plugin.h)");
  }
  library->abi_version_ = found;
  PluginEntryPoints& e = library->entry_points_;
  e.create = resolve<cartpole_plugin_create_fn>(handle, "cartpole_plugin_create", path, where);
  e.reset = resolve<cartpole_plugin_reset_fn>(handle, "cartpole_plugin_reset", path, where);
  e.update = resolve<cartpole_plugin_update_fn>(handle, "cartpole_plugin_update", path, where);
  e.channel_count = resolve<cartpole_plugin_channel_count_fn>(handle, "cartpole_plugin_channel_count", path, where);
  e.channel_name = resolve<cartpole_plugin_channel_name_fn>(handle, "cartpole_plugin_channel_name", path, where);
  e.channel_values = resolve<cartpole_plugin_channel_values_fn>(handle, "cartpole_plugin_channel_values", path, where);
  e.destroy = resolve<cartpole_plugin_destroy_fn>(handle, "cartpole_plugin_destroy", path, where);
  if (found >= 2) {
    // The run-state entry points: all three or none (version 1 had none).
    const char* const names[3] = {"cartpole_plugin_state_size", "cartpole_plugin_save_state", "cartpole_plugin_load_state"};
    void* found_symbols[3] = {dlsym(handle, names[0]), dlsym(handle, names[1]), dlsym(handle, names[2])};
    const int present = (found_symbols[0] != nullptr) + (found_symbols[1] != nullptr) + (found_symbols[2] != nullptr);
    if (present != 0 && present != 3) {
      std::string missing;
      for (int i = 0; i < 3; ++i) {
        if (found_symbols[i] == nullptr) missing += std::string(missing.empty() ? "" : ", ") + names[i];
      }
      throw Error(where + ": controller plugin '" + path + "' exports some of the run-state entry points but not " +
                  missing + " (a plugin that saves its state exports all three, one that cannot exports none)");
    }
    if (present == 3) {
      e.state_size = resolve<cartpole_plugin_state_size_fn>(handle, names[0], path, where);
      e.save_state = resolve<cartpole_plugin_save_state_fn>(handle, names[1], path, where);
      e.load_state = resolve<cartpole_plugin_load_state_fn>(handle, names[2], path, where);
    }
  }
  return library;
}

}  // namespace cartpole
