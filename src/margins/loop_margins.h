// Stability margins of a sampled state-feedback loop, broken at the plant input: the continuous
// plant ds/dt = A s + B u driven through a zero-order hold at period T, each state channel read
// `delay_steps[i]` whole periods late, and u = -K s_sensed. The loop transfer function is
//   L(z) = sum_i K_i z^-d_i [(zI - Ad)^-1 Bd]_i,   Ad = e^{AT}, Bd = int_0^T e^{As} ds B,
// and 1 + g L(z) = 0 has a root on the unit circle exactly where a gain g at the plant input puts
// a closed-loop pole on it. The margins come from a frequency sweep of L(e^{jωT}) over
// 0 < ω <= π/T (log-spaced points), each crossing refined by bisection (docs/margins.md):
//   gain margins    g at the real-axis crossings (-1/Re L), nearest below and above 1, each checked
//                   to change stability (spectral radius of the closed loop just beyond it)
//   phase margin    min over |L| = 1 crossings of |arg L + π| (wrapped to [0, π])
//   delay margin    min over |L| = 1 crossings of ((arg L + π) mod 2π) / ω: the input delay whose
//                   lag e^{-jωτ} reaches -1 (exact for whole periods; between them the e^{-jωτ}
//                   approximation of a sampled loop, checked against closed_loop_spectral_radius)
//   disk margin     α = 1 / max |S - 1/2|, S = 1/(1 + L) (the balanced disk, skew 0): every gain in
//                   [(2-α)/(2+α), (2+α)/(2-α)] and phase within ±2 atan(α/2), at once, is safe.
#pragma once

#include <Eigen/Core>
#include <complex>
#include <optional>
#include <vector>

namespace cartpole {

struct SampledLoop {
  Eigen::MatrixXd A;  // n × n, continuous plant
  Eigen::VectorXd B;  // n
  Eigen::RowVectorXd K;  // u = -K s_sensed
  double period = 1e-3;  // s, the hold's period T
  std::vector<int> delay_steps;  // per state channel (empty: none), whole periods
  // Filled by make_sampled_loop():
  Eigen::MatrixXd Ad;
  Eigen::VectorXd Bd;
};

// Checks the shapes (throws cartpole::Error naming what is wrong) and discretizes.
SampledLoop make_sampled_loop(const Eigen::MatrixXd& A, const Eigen::VectorXd& B, const Eigen::RowVectorXd& K,
                              double period, std::vector<int> delay_steps = {});

// L(e^{jωT}) at ω in rad/s.
std::complex<double> loop_response(const SampledLoop& loop, double omega);

// Spectral radius of the closed loop with `gain` at the plant input and a further input delay
// (s, any value >= 0: the held force reaches the plant `input_delay` later, a fractional period
// splitting each hold in two), from the augmented state-space model. < 1: stable.
double closed_loop_spectral_radius(const SampledLoop& loop, double gain, double input_delay = 0.0);

struct LoopMargins {
  // Gain factors at the plant input: the loop stays stable for gain_down < g < gain_up. gain_down 0:
  // stable down to no feedback at all; gain_up nullopt: no upper limit found (below 1e9).
  double gain_down = 0.0;
  std::optional<double> gain_up;
  std::optional<double> phase_margin_deg;    // nullopt: |L| never crosses 1
  std::optional<double> phase_crossover;     // rad/s of the crossing that sets it
  std::optional<double> delay_margin;        // s
  std::optional<double> delay_crossover;     // rad/s
  double disk_alpha = 0.0;                   // α
  double disk_gain_low = 0.0, disk_gain_high = 0.0;  // (2∓α)/(2±α); high inf for α >= 2
  double disk_phase_deg = 0.0;               // 2 atan(α/2)
  int frequency_points = 0;                  // of the sweep (before refinement)
};

// Throws cartpole::Error when the nominal loop (gain 1) is not stable: there are no margins then.
LoopMargins compute_loop_margins(const SampledLoop& loop);

}  // namespace cartpole
