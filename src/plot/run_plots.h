// The figures of a run: the paper's Figs 2-5 (case 1) / 6-9 (case 2) — pole angle, angular
// velocity, phase plane (theta vs theta_dot), control signal u = -F — plus cart position and the
// controller's adaptive signals (g_hat, eta_hat, when the tape has those channels). Disturbance
// windows are shaded on every time axis.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "src/plot/figure.h"
#include "cartpole/core/schedule.h"
#include "cartpole/core/tape.h"

namespace cartpole {

struct RunPlotOptions {
  int width = 1000;   // pixels
  int height = 600;
  std::vector<PlotFormat> formats = {PlotFormat::png, PlotFormat::svg};
};

// Figure name ("pole_angle", ...) and figure, for the tape.
std::vector<std::pair<std::string, Figure>> run_figures(const Tape& tape,
                                                        const std::vector<std::pair<double, double>>& windows,
                                                        const std::string& scenario_name);

// Every window of every schedule (always-on disturbances are not shaded).
std::vector<std::pair<double, double>> disturbance_windows(const std::vector<Schedule>& schedules);

// Writes each figure in each format to DIR/<name>.<ext> (DIR created), titled `title`, windows
// shaded from tape.disturbance_schedules. Returns the paths written.
std::vector<std::string> write_run_plots(const Tape& tape, const std::string& title, const std::string& directory,
                                         const RunPlotOptions& options = {});

}  // namespace cartpole
