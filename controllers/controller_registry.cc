#include "cartpole/controllers/controller_registry.h"

#include "controllers/builtin_controllers.h"

namespace cartpole {

ControllerRegistry& controller_registry() {
  static ControllerRegistry registry = [] {
    ControllerRegistry r("controller type");
    register_builtin_controllers(r);
    return r;
  }();
  return registry;
}

}  // namespace cartpole
