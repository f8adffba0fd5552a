// Fixture for the include-boundary check: a controller source that reaches past the boundary.
// Lines 6 and 7 must be reported; the others are allowed.
#include <cmath>
#include <Eigen/Core>
#include "controllers/controller.h"
#include "src/plant/plant.h"
#include <btBulletDynamicsCommon.h>
#include "src/core/signals.h"
