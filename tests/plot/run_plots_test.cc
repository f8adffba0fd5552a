#include "src/plot/run_plots.h"

#include "src/scenario/scenario.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "tests/plot/png_image.h"

namespace cartpole {
namespace {

namespace fs = std::filesystem;

// A damped oscillation on a 10 s tape with the PCT-RBFN adaptive channels.
Tape synthetic_tape(bool with_adaptive_channels) {
  Tape tape;
  if (with_adaptive_channels) tape.controller_channels = {"g_hat", "eta_hat"};
  for (int k = 0; k <= 10000; ++k) {
    const double t = 1e-3 * k;
    const double theta = 0.2 * std::exp(-t) * std::cos(5 * t);
    tape.t.push_back(t);
    tape.true_state.push_back({0.05 * t, 0.05, theta, -0.2 * std::exp(-t) * (std::cos(5 * t) + 5 * std::sin(5 * t))});
    tape.force_applied.push_back(-40 * theta);
    if (with_adaptive_channels) {
      tape.controller_values.push_back(1.0 + 2.0 * std::exp(-t));
      tape.controller_values.push_back(0.3 * t);
    }
  }
  return tape;
}

TEST(RunPlotsTest, WritesThePaperFiguresWithShadedDisturbanceWindows) {
  const fs::path dir = fs::temp_directory_path() / "cartpole_run_plots_test";
  fs::remove_all(dir);
  const Scenario scenario = load_scenario("scenarios/paper_case2_analytic.yaml");
  Tape tape = synthetic_tape(true);
  for (const DisturbanceSpec& d : scenario.disturbances) tape.disturbance_schedules.push_back(d.schedule);
  ASSERT_EQ(disturbance_windows(tape.disturbance_schedules).size(), 2u);
  RunPlotOptions options;
  options.width = 640;
  options.height = 400;
  const std::vector<std::string> written = write_run_plots(tape, scenario.name, dir.string(), options);
  EXPECT_EQ(written.size(), 12u);  // 6 figures × {png, svg}
  for (const char* name : {"pole_angle", "angular_velocity", "phase_plane", "control_signal", "cart_position",
                           "adaptive_signals"}) {
    const testing::PngImage image = testing::read_png((dir / (std::string(name) + ".png")).string());
    EXPECT_EQ(image.width, 640) << name;
    EXPECT_EQ(image.height, 400) << name;
    EXPECT_GT(image.distinct_colours(), 8u) << name;
    EXPECT_TRUE(fs::exists(dir / (std::string(name) + ".svg"))) << name;
  }
  // Time axes shade the φ windows; the phase plane (θ on x) does not.
  EXPECT_GT(testing::read_png((dir / "pole_angle.png").string()).count(255, 228, 196), 1000u);
  EXPECT_EQ(testing::read_png((dir / "phase_plane.png").string()).count(255, 228, 196), 0u);
}

TEST(RunPlotsTest, NoAdaptiveFigureWithoutTheChannelsAndNoShadeWithoutDisturbances) {
  const Scenario scenario = load_scenario("scenarios/paper_case1_analytic.yaml");
  ASSERT_TRUE(scenario.disturbances.empty());
  const auto figures = run_figures(synthetic_tape(false), disturbance_windows({}), scenario.name);
  ASSERT_EQ(figures.size(), 5u);
  for (const auto& [name, figure] : figures) {
    EXPECT_NE(name, "adaptive_signals");
    for (const PlotPanel& panel : figure.panels) EXPECT_TRUE(panel.shaded_x.empty()) << name;
  }
}

TEST(RunPlotsTest, ControlSignalIsMinusTheForce) {
  const Tape tape = synthetic_tape(true);
  const auto figures = run_figures(tape, {}, "s");
  ASSERT_EQ(figures[3].first, "control_signal");
  const PlotSeries& u = figures[3].second.panels[0].series[0];
  ASSERT_EQ(u.y.size(), tape.rows());
  for (size_t k = 0; k < tape.rows(); k += 1000) EXPECT_DOUBLE_EQ(u.y[k], -tape.force_applied[k]);
}

}  // namespace
}  // namespace cartpole
