// The balance metrics, one entry each: name, unit, definition and how it is computed from the
// tape. metrics.json, `cartpole list metrics` and the README's metric table all read this table,
// in its order. Adding a metric: a file defining `MetricDefinition <name>_metric()` (or a
// definition in builtin_metrics.cc) and one registration line there.
#pragma once

#include <functional>
#include <optional>
#include <string>

#include "cartpole/core/registry.h"
#include "cartpole/core/tape.h"

namespace cartpole {

struct MetricContext {
  double settling_band = 0.01;  // rad, band of settling_time and the recovery times
};

struct MetricDefinition {
  std::string name;        // the key under "metrics" in metrics.json
  std::string unit;        // SI, "1" dimensionless
  std::string definition;  // one line, as the README shows it
  // nullopt: the metric has no value for this tape (written as null), e.g. never settled.
  std::function<std::optional<double>(const Tape&, const MetricContext&)> compute;
};

using MetricRegistry = Registry<MetricDefinition>;

// The process-wide registry with the built-in metrics (src/metrics/builtin_metrics.cc).
MetricRegistry& metric_registry();

// First time from which |θ| stays within `band` over rows [from, rows), as an offset from
// tape.t[from]; none if the last row is outside the band.
std::optional<double> time_to_stay_within(const Tape& tape, size_t from, double band);

}  // namespace cartpole
