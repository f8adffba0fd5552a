// Fixture for the include-boundary check: a controller source that reaches past the boundary.
// Lines 6 and 7 must be reported; the others are allowed.
#include <cmath>
#include <Eigen/Core>
#include "cartpole/controllers/controller.h"
#include "cartpole/plant/plant.h"
#include <btBulletDynamicsCommon.h>
#include "cartpole/core/signals.h"
