// The controller types cartpole ships. Adding one: its own file pair defining
// `ControllerType <name>_controller_type()`, and one line in builtin_controllers.cc.
#pragma once

#include "cartpole/controllers/controller_registry.h"

namespace cartpole {

void register_builtin_controllers(ControllerRegistry& registry);

}  // namespace cartpole
