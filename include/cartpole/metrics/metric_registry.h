// The balance metrics, one entry each: name, unit, definition and how it is computed from the
// tape. metrics.json, `cartpole list metrics` and the README's metric table all read this table,
// in its order. Adding a metric: a file defining `MetricDefinition <name>_metric()` (or a
// definition in builtin_metrics.cc) and one registration line there; its accumulator sees every
// row once, in order (builtin_metrics.cc has the reusable ones: peak, integral, final value).
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "cartpole/core/registry.h"
#include "cartpole/core/tape.h"

namespace cartpole {

struct MetricContext {
  double settling_band = 0.01;  // rad, band of settling_time and the recovery times
};

// Sees the rows of one run in time order, each once, and keeps only what its metric needs: a run
// streamed to disk hands its rows over in chunks, so every metric costs constant memory whatever
// the duration (a 24 h run included). `rows` is the chunk holding row k.
class MetricAccumulator {
 public:
  virtual ~MetricAccumulator() = default;
  virtual void add(const Tape& rows, size_t k) = 0;
  // nullopt: no value for this run (written as null), e.g. never settled.
  virtual std::optional<double> value() const = 0;
};

struct MetricDefinition {
  std::string name;        // the key under "metrics" in metrics.json
  std::string unit;        // SI, "1" dimensionless
  std::string definition;  // one line, as the README shows it
  // A fresh accumulator for a run whose tape has `layout`'s columns (its rows are not read).
  std::function<std::unique_ptr<MetricAccumulator>(const Tape& layout, const MetricContext&)> start;
  // The least value the metric can take, when known (0 for magnitudes, peaks of |.|, integrals
  // of squares and times): a campaign refuses a pass bound below it, which no run could meet.
  std::optional<double> least = std::nullopt;
};

using MetricRegistry = Registry<MetricDefinition>;

// The process-wide registry with the built-in metrics (src/metrics/builtin_metrics.cc).
MetricRegistry& metric_registry();

// The first time from which |θ| stays within `band`, as an offset from the first row it is given;
// 0 if no row is outside, none if the last row is (never settled, or no rows).
class StayWithinBand {
 public:
  explicit StayWithinBand(double band) : band_(band) {}
  void add(double t, double theta);
  std::optional<double> value() const;

 private:
  double band_;
  bool started_ = false, saw_outside_ = false, last_outside_ = false;
  double t_from_ = 0.0, settled_at_ = 0.0;
};

}  // namespace cartpole
