#include "controllers/builtin_controllers.h"

#include "controllers/baselines/excited_lqr_controller.h"
#include "controllers/baselines/lqr_controller.h"
#include "controllers/baselines/pd_controller.h"
#include "controllers/baselines/zero_force_controller.h"
#include "controllers/pct_rbfn/pct_rbfn_controller.h"
#include "controllers/plugin/plugin_controller.h"

namespace cartpole {

void register_builtin_controllers(ControllerRegistry& registry) {
  registry.add(pct_rbfn_controller_type());
  registry.add(lqr_controller_type());
  registry.add(excited_lqr_controller_type());
  registry.add(pd_controller_type());
  registry.add(zero_force_controller_type());
  registry.add(plugin_controller_type());
}

}  // namespace cartpole
