#include "src/identify/experiment_log.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "cartpole/core/error.h"
#include "src/core/number_format.h"
#include "src/identify/csv_log.h"
#include "src/identify/run_directory_log.h"

namespace cartpole::identify {
namespace {

// Jitter of a logged time stamp that still counts as the same interval (relative).
constexpr double kIntervalTolerance = 1e-6;

std::string at_line(const ExperimentLog& log, size_t k) { return log.file + ":" + std::to_string(log.line[k]) + ": "; }

void require_finite(const ExperimentLog& log, const std::vector<double>& values, const char* column) {
  for (size_t k = 0; k < values.size(); ++k) {
    if (!std::isfinite(values[k])) {
      throw Error(at_line(log, k) + column + ": expected a finite number, got " + format_double(values[k]));
    }
  }
}

}  // namespace

void validate_log(ExperimentLog& log) {
  require_finite(log, log.t, "time");
  require_finite(log, log.force, "force");
  require_finite(log, log.x, "x");
  require_finite(log, log.theta, "theta");
  require_finite(log, log.x_dot, "x_dot");
  require_finite(log, log.theta_dot, "theta_dot");
  for (size_t k = 1; k < log.samples(); ++k) {
    if (!(log.t[k] > log.t[k - 1])) {
      throw Error(at_line(log, k) + "time " + format_audit_number(log.t[k]) + " s does not increase (the sample before is at " +
                  format_audit_number(log.t[k - 1]) + " s)");
    }
  }
  if (log.samples() < kMinimumSamples) {
    throw Error(log.file + ": too short: " + std::to_string(log.samples()) + " samples, the fit needs at least " +
                std::to_string(kMinimumSamples));
  }
  const double h = log.t[1] - log.t[0];
  for (size_t k = 1; k < log.samples(); ++k) {
    const double interval = log.t[k] - log.t[k - 1];
    if (std::abs(interval - h) > kIntervalTolerance * h) {
      throw Error(at_line(log, k) + (interval > h ? "a gap" : "an uneven interval") + ": " + format_audit_number(interval) +
                  " s after the sample before, the log's interval is " + format_audit_number(h) +
                  " s (the fit needs uniform samples)");
    }
  }
  log.sample_interval = h;
  const auto [lowest, highest] = std::minmax_element(log.theta.begin(), log.theta.end());
  if (*highest - *lowest < kMinimumThetaRange) {
    throw Error(log.file + ": the pole never leaves theta = " + format_audit_number(*lowest) + " rad (range " +
                format_audit_number(*highest - *lowest) + " rad, less than " + format_audit_number(kMinimumThetaRange) +
                "): the log shows nothing of the pole's dynamics");
  }
}

ExperimentLog read_experiment_log(const std::string& path) {
  ExperimentLog log = std::filesystem::is_directory(path) ? read_run_directory_log(path) : read_csv_log(path);
  validate_log(log);
  return log;
}

}  // namespace cartpole::identify
