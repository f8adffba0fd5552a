// Balance metrics: functions of the tape, computed in one pass over its rows. The per-run scalars
// are the entries of metric_registry() (metric_registry.h: name, unit, definition, computation);
// the per-window metrics and the controller's final channel values are computed here:
//   windows     per disturbance window [a, b): peak |θ| in it, and the recovery time after b until
//               |θ| stays within settling_band (0 if it already does; none if never)
//   controller  final value of each controller channel
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "cartpole/core/tape.h"
#include "cartpole/metrics/metric_registry.h"

namespace cartpole {

struct WindowMetrics {
  std::string disturbance;  // label of the disturbance
  double start = 0.0, end = 0.0;        // s
  double theta_peak_abs = 0.0;          // rad; 0 if the run ended before the window
  std::optional<double> recovery_time;  // s after `end`
};

struct BalanceMetrics {
  double duration = 0.0;  // s covered by the tape
  // Every registered metric, in registry order (nullopt: no value, e.g. never settled).
  std::vector<std::pair<std::string, std::optional<double>>> values;
  std::vector<WindowMetrics> windows;
  std::vector<std::pair<std::string, double>> controller_final;

  // For a run that ended early (fell, diverged, track_limit, interrupted): "stays within the band
  // until the end" says nothing when the end is not the scenario's, so settling_time and every
  // window's recovery_time become null (a run diverging at t = 1 ms had "settled" at 0).
  void forget_settling_of_an_early_end();
  // The metric `name`, or nullopt when it has no value. Throws cartpole::Error for a name that is
  // not registered.
  std::optional<double> find(const std::string& name) const;
  // The metric `name`; throws cartpole::Error if it is not registered or has no value.
  double value(const std::string& name) const;
};

// Every metric of a run from its rows, given in time order in one or more chunks (a streamed run:
// constant memory). `layout` supplies the columns (controller channels, disturbance schedules);
// `disturbance_labels` names each schedule of layout.disturbance_schedules.
class BalanceMetricsAccumulator {
 public:
  BalanceMetricsAccumulator(const Tape& layout, double settling_band, std::vector<std::string> disturbance_labels);
  void add_rows(const Tape& chunk);  // every row of the chunk, after those given before
  BalanceMetrics finish() const;

 private:
  struct Window {
    Schedule::Window window;
    std::string disturbance;
    double peak = 0.0;
    bool after = false;  // the recovery has started (a row at or after the window's end)
    StayWithinBand recovery;
  };
  std::vector<std::pair<std::string, std::unique_ptr<MetricAccumulator>>> metrics_;
  std::vector<Window> windows_;
  std::vector<std::string> controller_channels_;
  std::vector<double> controller_last_;
  bool any_row_ = false;
  double t_first_ = 0.0, t_last_ = 0.0;
};

// All rows of `tape` at once.
BalanceMetrics compute_balance_metrics(const Tape& tape, double settling_band,
                                       const std::vector<std::string>& disturbance_labels);

}  // namespace cartpole
