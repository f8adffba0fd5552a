// Runs two plants side by side from the same state under the same constant input and measures
// how far apart their trajectories get. Used to check the Bullet plant against the closed-form
// one (tests/plant/bullet_plant_test.cc) and to print the accuracy table (bench/).
#pragma once

#include "cartpole/plant/plant.h"

namespace cartpole {

struct TrajectoryDeviation {
  double max_abs_theta = 0.0;  // rad, max over the sample times of |theta_a - theta_b|
  double max_abs_x = 0.0;      // m
  int samples = 0;
};

// Both plants are set to `initial` and stepped for `duration` seconds; they are compared every
// max(a.dt(), b.dt()) seconds, so each plant's dt must divide that period evenly (else
// cartpole::Error).
TrajectoryDeviation compare_trajectories(Plant& a, Plant& b, const JointState& initial,
                                         const PlantInput& input, double duration);

}  // namespace cartpole
