#include "cartpole/metrics/balance_metrics.h"

#include <algorithm>
#include <cmath>

#include "cartpole/core/demand.h"
#include "cartpole/core/error.h"

namespace cartpole {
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

std::optional<double> BalanceMetrics::find(const std::string& name) const {
  for (const auto& [key, value] : values) {
    if (key == name) return value;
  }
  metric_registry().get(name, "BalanceMetrics");  // throws, naming the registered metrics
  return std::nullopt;  // registered, but computed on an empty tape
}

double BalanceMetrics::value(const std::string& name) const {
  const std::optional<double> v = find(name);
  if (!v) throw Error("metric '" + name + "' has no value for this run");
  return *v;
}

BalanceMetrics compute_balance_metrics(const Tape& tape, double settling_band,
                                       const std::vector<std::string>& disturbance_labels) {
  BalanceMetrics m;
  const size_t n = tape.rows();
  if (n == 0) return m;
  m.duration = tape.t.back() - tape.t.front();
  const MetricContext context{settling_band};
  for (const MetricDefinition& metric : metric_registry().entries()) {
    m.values.emplace_back(metric.name, metric.compute(tape, context));
  }

  CARTPOLE_DEMAND(disturbance_labels.size() == tape.disturbance_schedules.size());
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
