// When a disturbance acts: plain data shared by the simulator, the metrics, the plots and the
// renderer (it lives in core so that none of them needs the plant to read it).
#pragma once

#include <string>
#include <vector>

namespace cartpole {

// Windows are half-open [start, end) in sim time, s. A pulse train is `count` pulses of `width` s
// every `period` s from `start` (count 0 = unending, cut at `horizon`).
struct Schedule {
  struct Window {
    double start = 0.0;
    double end = 0.0;
  };
  std::vector<Window> windows;
  bool always = false;

  bool active(double t) const;
  static Schedule pulse_train(double start, double period, double width, int count, double horizon);
};

// The time grid of a run: a scenario's durations, delays and window edges are whole physics steps
// of plant.dt, since the loop counts steps rather than accumulating time.
// Whether `value` is a whole number of steps of `dt`, to within rounding of the decimal input.
bool whole_steps(double value, double dt);
// The two whole-step values either side of `value`, for a message: "0.03 or 0.031".
std::string nearest_whole_steps(double value, double dt);

}  // namespace cartpole
