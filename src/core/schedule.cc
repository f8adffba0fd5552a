#include "cartpole/core/schedule.h"

#include <algorithm>
#include <cmath>

#include "src/core/number_format.h"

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

bool whole_steps(double value, double dt) {
  const double steps = value / dt;
  return std::abs(steps - std::round(steps)) <= 1e-9 * std::max(1.0, steps);
}

std::string nearest_whole_steps(double value, double dt) {
  const double steps = value / dt;
  return format_double(std::floor(steps) * dt) + " or " + format_double(std::ceil(steps) * dt);
}

}  // namespace cartpole
