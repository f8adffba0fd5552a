// The engines cartpole ships. Adding one: a file defining `PlantEngine <name>_engine()` and one
// line here.
#include "cartpole/plant/engine_registry.h"
#include "src/plant/builtin_engines.h"

namespace cartpole {

EngineRegistry& engine_registry() {
  static EngineRegistry registry = [] {
    EngineRegistry r("plant engine");
    r.add(bullet_engine());
    r.add(analytic_engine());
    return r;
  }();
  return registry;
}

}  // namespace cartpole
