#include "src/plot/run_plots.h"

#include <filesystem>

#include "cartpole/core/error.h"

namespace cartpole {
namespace {

template <typename Value>
PlotSeries series(const std::vector<size_t>& rows, const std::vector<double>& x, Value value) {
  PlotSeries s;
  s.x.reserve(rows.size());
  s.y.reserve(rows.size());
  for (size_t k : rows) {
    s.x.push_back(x[k]);
    s.y.push_back(value(k));
  }
  return s;
}

PlotPanel time_panel(const std::string& title, const std::string& y_label, PlotSeries s,
                     const std::vector<std::pair<double, double>>& windows) {
  return PlotPanel{title, "t [s]", y_label, {std::move(s)}, windows};
}

}  // namespace

std::vector<std::pair<std::string, Figure>> run_figures(const Tape& tape,
                                                        const std::vector<std::pair<double, double>>& windows,
                                                        const std::string& scenario_name) {
  std::vector<size_t> rows(tape.rows());
  for (size_t k = 0; k < rows.size(); ++k) rows[k] = k;
  const std::string of = " — " + scenario_name;
  std::vector<std::pair<std::string, Figure>> figures;
  auto add = [&figures](const std::string& name, std::vector<PlotPanel> panels) {
    figures.emplace_back(name, Figure{std::move(panels)});
  };
  const auto& state = tape.true_state;
  add("pole_angle", {time_panel("Pole angle (paper Figs 2, 6)" + of, "θ [rad]",
                                series(rows, tape.t, [&](size_t k) { return state[k].theta; }), windows)});
  add("angular_velocity", {time_panel("Pole angular velocity (paper Figs 3, 7)" + of, "dθ/dt [rad/s]",
                                      series(rows, tape.t, [&](size_t k) { return state[k].theta_dot; }), windows)});
  std::vector<double> theta;
  for (const JointState& q : state) theta.push_back(q.theta);
  add("phase_plane", {PlotPanel{"Phase plane (paper Figs 4, 8)" + of, "θ [rad]", "dθ/dt [rad/s]",
                                {series(rows, theta, [&](size_t k) { return state[k].theta_dot; })}, {}}});
  // The paper's u is -F (controller.md, sign convention): plot what the paper plots.
  add("control_signal", {time_panel("Control signal (paper Figs 5, 9)" + of, "u = -F [N] (paper convention)",
                                    series(rows, tape.t, [&](size_t k) { return -tape.force_applied[k]; }), windows)});
  add("cart_position", {time_panel("Cart position" + of, "x [m]",
                                   series(rows, tape.t, [&](size_t k) { return state[k].x; }), windows)});
  std::vector<PlotPanel> adaptive;
  const std::pair<const char*, const char*> channels[] = {{"g_hat", "ĝ [rad/(N·s²)]"}, {"eta_hat", "η̂ [rad/s²]"}};
  for (const auto& [channel, label] : channels) {
    const int column = tape.controller_channel(channel);
    if (column < 0) continue;
    const size_t c = static_cast<size_t>(column);
    adaptive.push_back(time_panel(std::string("Adaptive signal ") + channel + of, label,
                                  series(rows, tape.t, [&](size_t k) { return tape.controller(k, c); }), windows));
  }
  if (!adaptive.empty()) add("adaptive_signals", std::move(adaptive));
  return figures;
}

std::vector<std::pair<double, double>> disturbance_windows(const std::vector<Schedule>& schedules) {
  std::vector<std::pair<double, double>> windows;
  for (const Schedule& schedule : schedules) {
    for (const Schedule::Window& w : schedule.windows) windows.emplace_back(w.start, w.end);
  }
  return windows;
}

std::vector<std::string> write_run_plots(const Tape& tape, const std::string& title, const std::string& directory,
                                         const RunPlotOptions& options) {
  if (tape.rows() < 2) throw Error(directory + ": cannot plot a run with fewer than 2 telemetry rows");
  std::error_code error;
  std::filesystem::create_directories(directory, error);
  if (error) throw Error(directory + ": cannot create the plot directory: " + error.message());
  std::vector<std::string> written;
  for (const auto& [name, figure] : run_figures(tape, disturbance_windows(tape.disturbance_schedules), title)) {
    for (PlotFormat format : options.formats) {
      const std::string path = (std::filesystem::path(directory) / (name + "." + extension(format))).string();
      render_figure(figure, path, format, options.width, options.height);
      written.push_back(path);
    }
  }
  return written;
}

}  // namespace cartpole
