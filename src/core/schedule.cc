#include "cartpole/core/schedule.h"

namespace cartpole {

bool Schedule::active(double t) const {
  if (always) return true;
  for (const Window& w : windows) {
    if (t >= w.start && t < w.end) return true;
  }
  return false;
}

Schedule Schedule::pulse_train(double start, double period, double width, int count, double horizon) {
  Schedule s;
  for (int k = 0; count == 0 || k < count; ++k) {
    const double t0 = start + k * period;
    if (t0 >= horizon) break;
    s.windows.push_back({t0, t0 + width});
  }
  return s;
}

}  // namespace cartpole
