// Balance metrics: pure functions of the tape (architecture.md, example 8). Definitions, with
// integrals taken over the tape's steps (row k holds over [t_k, t_{k+1}), rectangle rule, which is
// exact for the zero-order-held force):
//   theta_peak_abs     max |θ| over the run, rad (includes θ₀)
//   theta_undershoot   largest excursion opposite in sign to θ₀ (to the first non-zero θ if θ₀ = 0), rad
//   theta_rms          sqrt((1/T) ∫ θ² dt), rad
//   theta_iae          ∫ |θ| dt, rad·s;  theta_ise ∫ θ² dt, rad²·s;  theta_itae ∫ t |θ| dt, rad·s²
//   settling_time      first time after which |θ| stays within settling_band; none if it never does
//   force_max_abs      max |F_applied|, N;  force_sq_integral ∫ F_applied² dt, N²·s (= ∫u² dt)
//   saturation_time    total time the actuator's force or rate limit acted, s
//   cart_x_final, cart_x_dot_final, cart_x_max_abs   m, m/s, m
//   windows            per disturbance window [a, b): peak |θ| in it, and the recovery time after b
//                      until |θ| stays within settling_band (0 if it already does; none if never)
//   controller         final value of each controller channel
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "cartpole/core/tape.h"

namespace cartpole {

struct WindowMetrics {
  std::string disturbance;  // label of the disturbance
  double start = 0.0, end = 0.0;        // s
  double theta_peak_abs = 0.0;          // rad; 0 if the run ended before the window
  std::optional<double> recovery_time;  // s after `end`
};

struct BalanceMetrics {
  double duration = 0.0;  // s covered by the tape
  double theta_peak_abs = 0.0;
  double theta_undershoot = 0.0;
  double theta_rms = 0.0;
  double theta_iae = 0.0;
  double theta_ise = 0.0;
  double theta_itae = 0.0;
  double settling_band = 0.0;
  std::optional<double> settling_time;
  double force_max_abs = 0.0;
  double force_sq_integral = 0.0;
  double saturation_time = 0.0;
  double cart_x_final = 0.0;
  double cart_x_dot_final = 0.0;
  double cart_x_max_abs = 0.0;
  std::vector<WindowMetrics> windows;
  std::vector<std::pair<std::string, double>> controller_final;
};

// `disturbance_labels` names each schedule of tape.disturbance_schedules.
BalanceMetrics compute_balance_metrics(const Tape& tape, double settling_band,
                                       const std::vector<std::string>& disturbance_labels);

}  // namespace cartpole
