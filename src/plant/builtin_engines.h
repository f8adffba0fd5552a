#pragma once

#include "cartpole/plant/engine_registry.h"

namespace cartpole {

PlantEngine bullet_engine();    // src/plant/bullet_engine.cc
PlantEngine analytic_engine();  // src/plant/analytic_engine.cc

}  // namespace cartpole
