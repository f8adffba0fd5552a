#include "cartpole/metrics/balance_metrics.h"

#include <algorithm>
#include <cmath>

#include "src/core/demand.h"
#include "cartpole/core/error.h"

namespace cartpole {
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

BalanceMetricsAccumulator::BalanceMetricsAccumulator(const Tape& layout, double settling_band,
                                                     std::vector<std::string> disturbance_labels)
    : controller_channels_(layout.controller_channels) {
  const MetricContext context{settling_band};
  for (const MetricDefinition& metric : metric_registry().entries()) {
    metrics_.emplace_back(metric.name, metric.start(layout, context));
  }
  CARTPOLE_DEMAND(disturbance_labels.size() == layout.disturbance_schedules.size());
  for (size_t d = 0; d < layout.disturbance_schedules.size(); ++d) {
    for (const Schedule::Window& w : layout.disturbance_schedules[d].windows) {
      windows_.push_back(Window{w, disturbance_labels[d], 0.0, false, StayWithinBand(settling_band)});
    }
  }
}

void BalanceMetricsAccumulator::add_rows(const Tape& chunk) {
  const size_t channels = controller_channels_.size();
  for (size_t k = 0; k < chunk.rows(); ++k) {
    const double t = chunk.t[k];
    if (!any_row_) t_first_ = t;
    any_row_ = true;
    t_last_ = t;
    for (auto& [name, metric] : metrics_) metric->add(chunk, k);
    const double theta = chunk.true_state[k].theta;
    for (Window& w : windows_) {
      if (t >= w.window.start && t < w.window.end) w.peak = std::max(w.peak, std::abs(theta));
      // Recovery counts from the first row at the window's end (to 1e-12 s of rounding).
      if (!w.after && t >= w.window.end - 1e-12) w.after = true;
      if (w.after) w.recovery.add(t, theta);
    }
  }
  if (chunk.rows() > 0 && channels > 0) {
    controller_last_.assign(chunk.controller_values.end() - static_cast<std::ptrdiff_t>(channels),
                            chunk.controller_values.end());
  }
}

BalanceMetrics BalanceMetricsAccumulator::finish() const {
  BalanceMetrics m;
  if (!any_row_) return m;
  m.duration = t_last_ - t_first_;
  for (const auto& [name, metric] : metrics_) m.values.emplace_back(name, metric->value());
  for (const Window& w : windows_) {
    WindowMetrics wm;
    wm.disturbance = w.disturbance;
    wm.start = w.window.start;
    wm.end = w.window.end;
    wm.theta_peak_abs = w.peak;
    wm.recovery_time = w.recovery.value();
    m.windows.push_back(wm);
  }
  for (size_t c = 0; c < controller_channels_.size(); ++c) {
    m.controller_final.emplace_back(controller_channels_[c], controller_last_.empty() ? 0.0 : controller_last_[c]);
  }
  return m;
}

void BalanceMetrics::forget_settling_of_an_early_end() {
  for (auto& [name, value] : values) {
    if (name == "settling_time") value.reset();
  }
  for (WindowMetrics& window : windows) window.recovery_time.reset();
}

BalanceMetrics compute_balance_metrics(const Tape& tape, double settling_band,
                                       const std::vector<std::string>& disturbance_labels) {
  BalanceMetricsAccumulator accumulator(tape, settling_band, disturbance_labels);
  accumulator.add_rows(tape);
  return accumulator.finish();
}

}  // namespace cartpole
