// `cartpole identify --design`: a scenario for the user's rig that balances with LQR on the
// model's nominal and adds a documented excitation (chirp or PRBS) to the commanded force
// (controller type lqr_excited, controllers/baselines/excited_lqr_controller.h), whose run
// directory is the identifier's input. The amplitude is chosen so that |θ| stays below a bound:
// first from the linearized closed loop (θ scales with the amplitude), then checked by running the
// designed scenario on Bullet with the nominal model and lowered until the run keeps the bound.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "controllers/baselines/excited_lqr_controller.h"

namespace cartpole::identify {

struct DesignOptions {
  std::string model_path;
  std::string out;  // the scenario file to write
  ExcitationSignal excitation = ExcitationSignal::chirp;
  std::optional<double> amplitude;  // N; empty: chosen
  double theta_bound = 0.1;         // rad
  double duration = 20.0;           // s
  std::uint64_t seed = 1;
};

struct DesignResult {
  std::string scenario_text;          // what was written
  double amplitude = 0.0;             // N
  bool amplitude_given = false;
  double linear_theta_per_newton = 0.0;  // max |θ| of the linearized closed loop per N of amplitude
  double max_theta = 0.0;             // rad, the Bullet run of the written scenario
  int runs = 0;                       // Bullet runs the choice took
  std::array<double, 4> gain{};       // the LQR gain K on (x, ẋ, θ, θ̇)
};

// The largest |θ| bound accepted: beyond it the linearized design says nothing.
inline constexpr double kMaxThetaBound = 0.5;  // rad

// Throws cartpole::Error naming the option (--theta-bound, --amplitude, --duration, --model, --out)
// for bad input or an amplitude the bound cannot hold; writes `out` (atomically) only on success.
DesignResult design_experiment(const DesignOptions& options);

}  // namespace cartpole::identify
