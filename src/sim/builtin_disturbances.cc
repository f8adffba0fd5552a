#include "src/sim/builtin_disturbances.h"

namespace cartpole {

DisturbanceRegistry& disturbance_registry() {
  static DisturbanceRegistry registry = [] {
    DisturbanceRegistry r("disturbance kind");
    r.add(pole_torque_disturbance());
    r.add(paper_phi_disturbance());
    r.add(force_at_point_disturbance());
    r.add(cart_force_disturbance());
    r.add(impulse_disturbance());
    return r;
  }();
  return registry;
}

}  // namespace cartpole
