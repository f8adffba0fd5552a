// One recorded experiment as the identifier reads it: samples at a uniform interval of the
// commanded cart force (held over the interval that follows it) and the measured cart position
// and pole angle, from a CSV log (csv_log.cc) or a cartpole run directory (run_directory_log.cc).
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace cartpole::identify {

struct ExperimentLog {
  std::string source;            // the file or directory, for messages
  std::string file;              // the file the rows come from (source/telemetry.csv for a run)
  double sample_interval = 0.0;  // s
  int substeps = 1;              // physics steps per sample (a run's control period in its steps)
  std::vector<double> t;         // s
  std::vector<double> force;     // N, commanded, held over [t_k, t_k+1)
  std::vector<double> x;         // m, measured
  std::vector<double> theta;     // rad, measured, from upright
  std::vector<double> x_dot;     // m/s, empty when not logged
  std::vector<double> theta_dot; // rad/s, empty when not logged
  std::vector<size_t> line;      // the file line of each sample
  std::optional<double> gravity; // m/s², a run directory's scenario gravity

  size_t samples() const { return t.size(); }
  double physics_step() const { return sample_interval / substeps; }
};

// The fewest samples a log must have, and the smallest range of θ that shows the pole moving.
inline constexpr size_t kMinimumSamples = 50;
inline constexpr double kMinimumThetaRange = 1e-3;  // rad

// Checks what the fit needs and throws cartpole::Error naming the file and line: a value that is
// not finite, time not increasing, an interval that differs from the first one (a gap or jitter
// beyond 1e-6 of the interval), fewer than kMinimumSamples samples, a pole that never leaves one
// angle. Sets sample_interval.
void validate_log(ExperimentLog& log);

// A run directory (a directory) or a CSV log (a file); validated.
ExperimentLog read_experiment_log(const std::string& path);

}  // namespace cartpole::identify
