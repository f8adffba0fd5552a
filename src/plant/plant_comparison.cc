#include "src/plant/plant_comparison.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "cartpole/core/error.h"

namespace cartpole {
namespace {

int steps_per_period(const Plant& plant, double period) {
  const double ratio = period / plant.dt();
  const long steps = std::lround(ratio);
  if (steps < 1 || std::abs(ratio - static_cast<double>(steps)) > 1e-9 * ratio) {
    throw Error("compare_trajectories: plant '" + plant.name() + "' step " + std::to_string(plant.dt()) +
                " s does not divide the comparison period " + std::to_string(period) + " s");
  }
  return static_cast<int>(steps);
}

}  // namespace

TrajectoryDeviation compare_trajectories(Plant& a, Plant& b, const JointState& initial,
                                         const PlantInput& input, double duration) {
  const double period = std::max(a.dt(), b.dt());
  const int steps_a = steps_per_period(a, period);
  const int steps_b = steps_per_period(b, period);
  const long samples = std::lround(duration / period);
  a.set_state(initial);
  b.set_state(initial);
  TrajectoryDeviation deviation;
  for (long sample = 0; sample < samples; ++sample) {
    for (int i = 0; i < steps_a; ++i) a.step(input);
    for (int i = 0; i < steps_b; ++i) b.step(input);
    const JointState qa = a.state(), qb = b.state();
    deviation.max_abs_theta = std::max(deviation.max_abs_theta, std::abs(qa.theta - qb.theta));
    deviation.max_abs_x = std::max(deviation.max_abs_x, std::abs(qa.x - qb.x));
    ++deviation.samples;
  }
  return deviation;
}

}  // namespace cartpole
