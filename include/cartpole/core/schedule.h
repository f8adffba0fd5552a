// When a disturbance acts: plain data shared by the simulator, the metrics, the plots and the
// renderer (it lives in core so that none of them needs the plant to read it).
#pragma once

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

}  // namespace cartpole
