// The disturbance kinds cartpole ships, one file each in src/sim/disturbance_kinds/. Adding one:
// a file defining `DisturbanceKind <name>_disturbance()` and one line in builtin_disturbances.cc.
#pragma once

#include "cartpole/sim/disturbance_registry.h"

namespace cartpole {

DisturbanceKind pole_torque_disturbance();
DisturbanceKind paper_phi_disturbance();
DisturbanceKind force_at_point_disturbance();
DisturbanceKind cart_force_disturbance();
DisturbanceKind impulse_disturbance();

}  // namespace cartpole
