#include "cartpole/metrics/balance_metrics.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace cartpole {
namespace {

// First time from which |θ| stays within `band` over rows [from, rows), as an offset from
// tape.t[from]; none if the last row is outside the band.
std::optional<double> time_to_stay_within(const Tape& tape, size_t from, double band) {
  const size_t n = tape.rows();
  if (from >= n) return std::nullopt;
  size_t last_outside = n;  // none
  for (size_t k = from; k < n; ++k) {
    if (std::abs(tape.true_state[k].theta) > band) last_outside = k;
  }
  if (last_outside == n) return 0.0;
  if (last_outside + 1 >= n) return std::nullopt;
  return tape.t[last_outside + 1] - tape.t[from];
}

}  // namespace

BalanceMetrics compute_balance_metrics(const Tape& tape, double settling_band,
                                       const std::vector<std::string>& disturbance_labels) {
  BalanceMetrics m;
  m.settling_band = settling_band;
  const size_t n = tape.rows();
  if (n == 0) return m;
  m.duration = tape.t.back() - tape.t.front();

  const double theta0 = tape.true_state.front().theta;
  double reference_sign = theta0 > 0 ? 1.0 : theta0 < 0 ? -1.0 : 0.0;
  for (size_t k = 0; k < n; ++k) {
    const JointState& s = tape.true_state[k];
    const double abs_theta = std::abs(s.theta);
    m.theta_peak_abs = std::max(m.theta_peak_abs, abs_theta);
    if (reference_sign == 0.0 && s.theta != 0.0) reference_sign = s.theta > 0 ? 1.0 : -1.0;
    m.theta_undershoot = std::max(m.theta_undershoot, -reference_sign * s.theta);
    m.cart_x_max_abs = std::max(m.cart_x_max_abs, std::abs(s.x));
    m.force_max_abs = std::max(m.force_max_abs, std::abs(tape.force_applied[k]));
    if (k + 1 < n) {
      const double h = tape.t[k + 1] - tape.t[k];
      m.theta_iae += abs_theta * h;
      m.theta_ise += s.theta * s.theta * h;
      m.theta_itae += tape.t[k] * abs_theta * h;
      m.force_sq_integral += tape.force_applied[k] * tape.force_applied[k] * h;
      if (tape.actuator_limiting[k] != 0) m.saturation_time += h;
    }
  }
  m.theta_rms = m.duration > 0.0 ? std::sqrt(m.theta_ise / m.duration) : std::abs(theta0);
  m.settling_time = time_to_stay_within(tape, 0, settling_band);
  m.cart_x_final = tape.true_state.back().x;
  m.cart_x_dot_final = tape.true_state.back().x_dot;

  assert(disturbance_labels.size() == tape.disturbance_schedules.size());
  for (size_t d = 0; d < tape.disturbance_schedules.size(); ++d) {
    for (const Schedule::Window& w : tape.disturbance_schedules[d].windows) {
      WindowMetrics wm;
      wm.disturbance = disturbance_labels[d];
      wm.start = w.start;
      wm.end = w.end;
      size_t after = n;
      for (size_t k = 0; k < n; ++k) {
        if (tape.t[k] >= w.start && tape.t[k] < w.end) {
          wm.theta_peak_abs = std::max(wm.theta_peak_abs, std::abs(tape.true_state[k].theta));
        }
        if (after == n && tape.t[k] >= w.end - 1e-12) after = k;
      }
      wm.recovery_time = time_to_stay_within(tape, after, settling_band);
      m.windows.push_back(wm);
    }
  }
  for (size_t c = 0; c < tape.controller_channels.size(); ++c) {
    m.controller_final.emplace_back(tape.controller_channels[c], tape.controller(n - 1, c));
  }
  return m;
}

}  // namespace cartpole
