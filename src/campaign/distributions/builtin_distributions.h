// The distributions cartpole ships, one file each beside this one; builtin_distributions.cc
// registers them.
#pragma once

#include "src/campaign/distribution_registry.h"

namespace cartpole {

Distribution uniform_distribution();
Distribution normal_distribution();
Distribution lognormal_distribution();
Distribution choice_distribution();

}  // namespace cartpole
