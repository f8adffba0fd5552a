#include "controllers/baselines/excited_lqr_controller.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "cartpole/controllers/table_controller_type.h"

namespace cartpole {
namespace {

constexpr int kLfsrBits = 10;
constexpr std::int64_t kLfsrPeriod = (1 << kLfsrBits) - 1;

ExcitationSignal excitation_from_string(std::string_view text) {
  if (text == "chirp") return ExcitationSignal::chirp;
  if (text == "prbs") return ExcitationSignal::prbs;
  throw_field_error("excitation", "expected chirp or prbs, got '" + std::string(text) + "'");
}

const ExcitedLqrConfig& validated(const ExcitedLqrConfig& config) {
  config.validate();
  return config;
}

}  // namespace

std::string to_string(ExcitationSignal signal) { return signal == ExcitationSignal::chirp ? "chirp" : "prbs"; }

void ExcitedLqrConfig::validate() const {
  LqrConfig::validate();
  require_positive("excitation_amplitude", excitation_amplitude, "N");
  require_positive("chirp_start_hz", chirp_start_hz, "Hz");
  require_positive("chirp_end_hz", chirp_end_hz, "Hz");
  require_positive("chirp_sweep_time", chirp_sweep_time, "s");
  require_positive("prbs_bit_time", prbs_bit_time, "s");
  if (prbs_seed < 1 || prbs_seed > kLfsrPeriod) {
    throw_field_error("prbs_seed", "expected a whole number in 1 .. " + std::to_string(kLfsrPeriod) + " (the LFSR's start), got " +
                                       std::to_string(prbs_seed));
  }
}

const std::vector<ConfigField<ExcitedLqrConfig>>& excited_lqr_config_fields() {
  using C = ExcitedLqrConfig;
  static const std::vector<ConfigField<C>> fields = [] {
    std::vector<ConfigField<C>> f;
    // LQR's own fields, the same names and meaning.
    for (const ConfigField<LqrConfig>& l : lqr_config_fields()) {
      f.push_back({l.name, l.unit, l.description, [set = l.set](C& c, std::string_view text) { set(c, text); },
                   [get = l.get](const C& c) { return get(c); }});
    }
    f.push_back({"excitation", "", "signal added to the commanded force: chirp (linear sweep) or prbs (maximum-length binary sequence)",
                 [](C& c, std::string_view text) { c.excitation = excitation_from_string(text); },
                 [](const C& c) { return to_string(c.excitation); }});
    f.push_back(real_field<C>("excitation_amplitude", "N", "excitation amplitude A (chirp: peak; prbs: ±A)", &C::excitation_amplitude));
    f.push_back(real_field<C>("chirp_start_hz", "Hz", "chirp frequency at the start of each sweep", &C::chirp_start_hz));
    f.push_back(real_field<C>("chirp_end_hz", "Hz", "chirp frequency at the end of each sweep", &C::chirp_end_hz));
    f.push_back(real_field<C>("chirp_sweep_time", "s", "chirp sweep duration T (the sweep repeats)", &C::chirp_sweep_time));
    f.push_back(real_field<C>("prbs_bit_time", "s", "prbs: how long each bit is held", &C::prbs_bit_time));
    f.push_back({"prbs_seed", "1", "prbs: the 10-bit LFSR's starting state, 1 .. 1023",
                 [](C& c, std::string_view text) { c.prbs_seed = parse_integer_field("prbs_seed", text); },
                 [](const C& c) { return std::to_string(c.prbs_seed); }});
    return f;
  }();
  return fields;
}

Excitation::Excitation(const ExcitedLqrConfig& config) : config_(config) {
  // x^10 + x^7 + 1 is primitive: every nonzero start runs through all 1023 states.
  unsigned state = static_cast<unsigned>(config.prbs_seed);
  bits_.reserve(kLfsrPeriod);
  for (std::int64_t i = 0; i < kLfsrPeriod; ++i) {
    bits_.push_back((state & 1u) ? 1 : -1);
    const unsigned feedback = ((state >> 0) ^ (state >> 3)) & 1u;
    state = (state >> 1) | (feedback << (kLfsrBits - 1));
  }
}

double Excitation::at(long long update) const {
  const double t = static_cast<double>(update) * config_.dt;
  if (config_.excitation == ExcitationSignal::chirp) {
    const double T = config_.chirp_sweep_time;
    const double tau = t - T * std::floor(t / T);
    const double phase = config_.chirp_start_hz * tau + (config_.chirp_end_hz - config_.chirp_start_hz) * tau * tau / (2.0 * T);
    return config_.excitation_amplitude * std::sin(2.0 * std::numbers::pi * phase);
  }
  // Bit index by whole updates per bit, so the edges fall on control updates exactly.
  const long long updates_per_bit = std::max<long long>(1, std::llround(config_.prbs_bit_time / config_.dt));
  return config_.excitation_amplitude * bits_[static_cast<size_t>((update / updates_per_bit) % kLfsrPeriod)];
}

ExcitedLqrController::ExcitedLqrController(const ExcitedLqrConfig& config)
    : lqr_(validated(config)), excitation_(config) {
  reset();
}

void ExcitedLqrController::reset() {
  lqr_.reset();
  updates_ = 0;
  last_.assign(channel_names().size(), 0.0);
}

double ExcitedLqrController::update(const SensedState& sensed) {
  const double feedback = lqr_.update(sensed);
  const double e = excitation_.at(updates_++);
  last_ = {feedback, e, feedback + e};
  return feedback + e;
}

const std::vector<std::string>& ExcitedLqrController::channel_names() const {
  static const std::vector<std::string> names = {"force_feedback", "excitation", "force"};
  return names;
}

std::optional<ControllerSnapshot> ExcitedLqrController::snapshot() const {
  std::vector<double> values = last_;
  values.push_back(static_cast<double>(updates_));
  return ControllerSnapshot{type(), values};
}

void ExcitedLqrController::restore(const ControllerSnapshot& snapshot) {
  check_snapshot_shape(snapshot, type(), last_.size() + 1);
  last_.assign(snapshot.values.begin(), snapshot.values.end() - 1);
  updates_ = std::llround(snapshot.values.back());
}

ControllerType excited_lqr_controller_type() {
  return table_controller_type<ExcitedLqrConfig, ExcitedLqrController>(
      "lqr_excited", "LQR with a chirp or PRBS excitation added to the commanded force (cartpole identify --design)",
      excited_lqr_config_fields(), {}, &ExcitedLqrConfig::nominal);
}

}  // namespace cartpole
