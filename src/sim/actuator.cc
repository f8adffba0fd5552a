#include "cartpole/sim/actuator.h"

#include <algorithm>
#include <cmath>

namespace cartpole {

double Actuator::apply(double commanded, double dt) {
  const double wanted = config_.gain * commanded;  // gain 1: the command itself, bit for bit
  double f = wanted;
  if (std::isfinite(config_.rate_limit)) {
    const double max_change = config_.rate_limit * dt;
    f = std::clamp(f, applied_ - max_change, applied_ + max_change);
  }
  f = std::clamp(f, -config_.force_limit, config_.force_limit);
  limiting_ = f != wanted;
  applied_ = f;
  return f;
}

}  // namespace cartpole
