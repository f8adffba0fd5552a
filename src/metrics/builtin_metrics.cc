// The built-in balance metrics. Integrals use the rectangle rule over the tape's steps (row k
// holds over [t_k, t_{k+1}), exact for the zero-order-held force). The order here is the order of
// metrics.json.
#include <algorithm>
#include <cmath>
#include <limits>

#include "cartpole/metrics/metric_registry.h"

namespace cartpole {
namespace {

// Σ f(k)·(t_{k+1} − t_k) over the rows but the last.
template <class F>
double integral(const Tape& tape, F f) {
  double sum = 0.0;
  for (size_t k = 0; k + 1 < tape.rows(); ++k) sum += f(k) * (tape.t[k + 1] - tape.t[k]);
  return sum;
}

template <class F>
double max_over_rows(const Tape& tape, F f) {
  double best = 0.0;
  for (size_t k = 0; k < tape.rows(); ++k) best = std::max(best, f(k));
  return best;
}

double theta(const Tape& tape, size_t k) { return tape.true_state[k].theta; }

double theta_ise(const Tape& tape) {
  return integral(tape, [&](size_t k) { return theta(tape, k) * theta(tape, k); });
}

double theta_undershoot(const Tape& tape) {
  const double theta0 = tape.true_state.front().theta;
  double reference_sign = theta0 > 0 ? 1.0 : theta0 < 0 ? -1.0 : 0.0;
  double undershoot = 0.0;
  for (size_t k = 0; k < tape.rows(); ++k) {
    const double t = theta(tape, k);
    if (reference_sign == 0.0 && t != 0.0) reference_sign = t > 0 ? 1.0 : -1.0;
    undershoot = std::max(undershoot, -reference_sign * t);
  }
  return undershoot;
}

MetricDefinition metric(std::string name, std::string unit, std::string definition,
                        std::function<double(const Tape&, const MetricContext&)> compute) {
  return {std::move(name), std::move(unit), std::move(definition),
          [compute](const Tape& tape, const MetricContext& context) -> std::optional<double> {
            return compute(tape, context);
          }};
}

void register_builtin_metrics(MetricRegistry& r) {
  r.add(metric("theta_peak_abs", "rad", "max |θ| over the run (includes θ₀)", [](const Tape& tape, const MetricContext&) {
    return max_over_rows(tape, [&](size_t k) { return std::abs(theta(tape, k)); });
  }));
  r.add(metric("theta_undershoot", "rad",
               "largest excursion opposite in sign to θ₀ (to the first non-zero θ if θ₀ = 0)",
               [](const Tape& tape, const MetricContext&) { return theta_undershoot(tape); }));
  r.add(metric("theta_rms", "rad", "sqrt((1/T) ∫θ² dt)", [](const Tape& tape, const MetricContext&) {
    const double duration = tape.t.back() - tape.t.front();
    return duration > 0.0 ? std::sqrt(theta_ise(tape) / duration) : std::abs(tape.true_state.front().theta);
  }));
  r.add(metric("theta_iae", "rad*s", "∫|θ| dt", [](const Tape& tape, const MetricContext&) {
    return integral(tape, [&](size_t k) { return std::abs(theta(tape, k)); });
  }));
  r.add(metric("theta_ise", "rad^2*s", "∫θ² dt", [](const Tape& tape, const MetricContext&) { return theta_ise(tape); }));
  r.add(metric("theta_itae", "rad*s^2", "∫t|θ| dt", [](const Tape& tape, const MetricContext&) {
    return integral(tape, [&](size_t k) { return tape.t[k] * std::abs(theta(tape, k)); });
  }));
  r.add({"settling_time", "s", "first time after which |θ| stays within settling_band; null if never",
         [](const Tape& tape, const MetricContext& context) { return time_to_stay_within(tape, 0, context.settling_band); }});
  r.add(metric("settling_band", "rad", "the band of settling_time and the recovery times (metrics.settling_band)",
               [](const Tape&, const MetricContext& context) { return context.settling_band; }));
  r.add(metric("force_max_abs", "N", "max |F| of the applied force", [](const Tape& tape, const MetricContext&) {
    return max_over_rows(tape, [&](size_t k) { return std::abs(tape.force_applied[k]); });
  }));
  r.add(metric("force_sq_integral", "N^2*s", "∫F² dt of the applied force (= ∫u² dt)",
               [](const Tape& tape, const MetricContext&) {
                 return integral(tape, [&](size_t k) { return tape.force_applied[k] * tape.force_applied[k]; });
               }));
  r.add(metric("saturation_time", "s", "total time the actuator's force or rate limit acted",
               [](const Tape& tape, const MetricContext&) {
                 return integral(tape, [&](size_t k) { return tape.actuator_limiting[k] != 0 ? 1.0 : 0.0; });
               }));
  r.add(metric("cart_x_final", "m", "cart position at the end",
               [](const Tape& tape, const MetricContext&) { return tape.true_state.back().x; }));
  r.add(metric("cart_x_dot_final", "m/s", "cart velocity at the end",
               [](const Tape& tape, const MetricContext&) { return tape.true_state.back().x_dot; }));
  r.add(metric("cart_x_max_abs", "m", "max |x| over the run", [](const Tape& tape, const MetricContext&) {
    return max_over_rows(tape, [&](size_t k) { return std::abs(tape.true_state[k].x); });
  }));
  // The adaptive robust gain of (23): whether it stays bounded under noise is what the robust
  // adaptation options are judged by (docs/controller-extensions.md).
  r.add({"eta_hat_peak", "rad/s^2", "max of the controller channel eta_hat (PCT-RBFN's η̂); null for controllers without it",
         [](const Tape& tape, const MetricContext&) -> std::optional<double> {
           const int column = tape.controller_channel("eta_hat");
           if (column < 0 || tape.rows() == 0) return std::nullopt;
           double peak = -std::numeric_limits<double>::infinity();
           for (size_t k = 0; k < tape.rows(); ++k) peak = std::max(peak, tape.controller(k, static_cast<size_t>(column)));
           return peak;
         }});
}

}  // namespace

MetricRegistry& metric_registry() {
  static MetricRegistry registry = [] {
    MetricRegistry r("metric");
    register_builtin_metrics(r);
    return r;
  }();
  return registry;
}

}  // namespace cartpole
