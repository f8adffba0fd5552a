// LQR with an identification excitation: the LQR law of lqr_controller.h (designed on the nominal
// plant) plus a known signal added to the commanded force, so that the force a run records
// (telemetry.csv's force_command) carries the excitation and the pole still balances. Written by
// `cartpole identify --design` (docs/identification.md, "Experiment design").
//   chirp: e(t) = A sin(2π (f0 τ + (f1 − f0) τ² / (2 T))), τ = t mod T (a linear sweep f0 → f1
//          over T, repeated);
//   prbs:  e(t) = ±A, the bits of a maximum-length sequence (10-bit Fibonacci LFSR, taps 10 and 7,
//          period 1023 bits) held for bit_time each; the seed picks the sequence's starting point.
// t counts control updates from the run's start (t = k · dt), so a run is reproducible bit for bit.
#pragma once

#include <string>
#include <vector>

#include "controllers/baselines/lqr_controller.h"

namespace cartpole {

enum class ExcitationSignal { chirp, prbs };
std::string to_string(ExcitationSignal signal);

struct ExcitedLqrConfig : LqrConfig {
  ExcitationSignal excitation = ExcitationSignal::chirp;
  double excitation_amplitude = 1.0;  // N
  double chirp_start_hz = 0.2;
  double chirp_end_hz = 5.0;
  double chirp_sweep_time = 10.0;     // s
  double prbs_bit_time = 0.05;        // s
  std::int64_t prbs_seed = 1;         // 1 .. 1023: the LFSR's starting state

  void validate() const;  // throws cartpole::Error naming the field
};

const std::vector<ConfigField<ExcitedLqrConfig>>& excited_lqr_config_fields();

// The excitation alone, at control update k (t = k · dt). Shared with the experiment design
// (src/identify/experiment_design.cc), which predicts its response before running it.
class Excitation {
 public:
  explicit Excitation(const ExcitedLqrConfig& config);
  double at(long long update) const;

 private:
  ExcitedLqrConfig config_;
  std::vector<signed char> bits_;  // ±1, one LFSR period from the seed's state
};

class ExcitedLqrController final : public Controller {
 public:
  explicit ExcitedLqrController(const ExcitedLqrConfig& config);

  std::string type() const override { return "lqr_excited"; }
  void reset() override;
  double update(const SensedState& sensed) override;
  const std::vector<std::string>& channel_names() const override;
  std::vector<double> channel_values() const override { return last_; }
  // The last channel values and the update count (the excitation's clock).
  std::optional<ControllerSnapshot> snapshot() const override;
  void restore(const ControllerSnapshot& snapshot) override;
  std::optional<std::array<double, 4>> linear_state_feedback() const override { return lqr_.linear_state_feedback(); }

  const LqrController& lqr() const { return lqr_; }
  const Excitation& excitation() const { return excitation_; }

 private:
  LqrController lqr_;
  Excitation excitation_;
  long long updates_ = 0;
  std::vector<double> last_;  // feedback, excitation, force
};

// The registry entry (controllers/builtin_controllers.cc).
ControllerType excited_lqr_controller_type();

}  // namespace cartpole
