#include "src/plot/figure.h"

#include <plplot/plstream.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include "cartpole/core/error.h"

namespace cartpole {
namespace {

// Colour map 0 slots used here (PLplot indexes its palette; the defaults are redefined so the
// figures look the same on every driver).
constexpr int kInk = 1, kShade = 2, kFirstSeries = 3;
constexpr int kSeriesColours[][3] = {{31, 119, 180}, {214, 39, 40}, {44, 160, 44}, {148, 103, 189}};

struct Range {
  double low = std::numeric_limits<double>::infinity();
  double high = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (std::isfinite(v)) low = std::min(low, v), high = std::max(high, v);
  }
  // A little headroom, and a non-empty range for constant data.
  Range padded(double fraction) const {
    const double span = high - low;
    const double pad = span > 0 ? fraction * span : std::max(1e-3, 0.1 * std::abs(high));
    return {low - pad, high + pad};
  }
};

}  // namespace

PlotSeries simplified_for_pixels(const PlotSeries& series, double x_per_pixel, double y_per_pixel) {
  const size_t n = std::min(series.x.size(), series.y.size());
  PlotSeries kept;
  for (size_t i = 0; i < n; ++i) {
    const bool moved = kept.x.empty() || std::abs(series.x[i] - kept.x.back()) >= 0.5 * x_per_pixel ||
                       std::abs(series.y[i] - kept.y.back()) >= 0.5 * y_per_pixel;
    if (moved || i + 1 == n) {
      kept.x.push_back(series.x[i]);
      kept.y.push_back(series.y[i]);
    }
  }
  return kept;
}

namespace {

void draw_panel(plstream& pls, const PlotPanel& panel, const std::string& path, int width, int panel_height) {
  Range x_range, y_range;
  for (const PlotSeries& s : panel.series) {
    for (double v : s.x) x_range.add(v);
    for (double v : s.y) y_range.add(v);
  }
  if (!(x_range.low <= x_range.high) || !(y_range.low <= y_range.high)) {
    throw Error(path + ": panel '" + panel.title + "' has no finite data to plot");
  }
  if (x_range.high == x_range.low) x_range = x_range.padded(0.0);
  const Range y = y_range.padded(0.05);
  pls.adv(0);
  pls.vsta();
  pls.wind(x_range.low, x_range.high, y.low, y.high);
  pls.col0(kShade);
  for (const auto& [start, end] : panel.shaded_x) {
    const double a = std::max(start, x_range.low), b = std::min(end, x_range.high);
    if (!(a < b)) continue;
    const PLFLT xs[4] = {a, b, b, a};
    const PLFLT ys[4] = {y.low, y.low, y.high, y.high};
    pls.fill(4, xs, ys);
  }
  pls.col0(kInk);
  pls.width(1.0);
  pls.box("bcnstg", 0.0, 0, "bcnstvg", 0.0, 0);
  pls.lab(panel.x_label.c_str(), panel.y_label.c_str(), panel.title.c_str());
  pls.width(1.5);
  for (size_t i = 0; i < panel.series.size(); ++i) {
    // Long tapes (20 000 rows) are drawn at the output's resolution, so SVGs stay small.
    const PlotSeries s = simplified_for_pixels(panel.series[i], (x_range.high - x_range.low) / width,
                                               (y.high - y.low) / panel_height);
    pls.col0(kFirstSeries + static_cast<int>(i % std::size(kSeriesColours)));
    pls.line(static_cast<PLINT>(s.x.size()), s.x.data(), s.y.data());
  }
}

}  // namespace

std::string extension(PlotFormat format) { return format == PlotFormat::png ? "png" : "svg"; }

void render_figure(const Figure& figure, const std::string& path, PlotFormat format, int width, int height) {
  if (figure.panels.empty()) throw Error(path + ": figure has no panels");
  // Cairo cannot make an image past 32767 pixels a side (PLplot then writes an empty file), and
  // 8192 x 8192 is already 256 MiB of pixels: the same bound as a video frame's.
  if (width < kMinPlotPixels || height < kMinPlotPixels || width > kMaxPlotPixels || height > kMaxPlotPixels) {
    throw Error(path + ": plot size must be " + std::to_string(kMinPlotPixels) + " to " + std::to_string(kMaxPlotPixels) +
                " pixels a side (got " + std::to_string(width) + "x" + std::to_string(height) + ")");
  }
  const std::filesystem::path target(path);
  std::string temporary_name(1, '.');  // appended piecewise: GCC 12 -Wrestrict misfires on "." + string
  temporary_name += target.filename().string();
  temporary_name += ".tmp";
  temporary_name += std::to_string(::getpid());
  const std::filesystem::path temporary = target.parent_path() / temporary_name;
  // PLplot exits the process when it cannot open its output; find out first, with a clear error.
  if (!std::ofstream(temporary).good()) throw Error(path + ": cannot write the plot (directory missing or read-only)");
  {
    plstream pls;
    pls.sdev(format == PlotFormat::png ? "pngcairo" : "svg");
    pls.sfnam(temporary.c_str());
    pls.spage(0.0, 0.0, width, height, 0, 0);
    pls.scolbg(255, 255, 255);
    pls.scol0(kInk, 0, 0, 0);
    pls.scol0(kShade, 255, 228, 196);  // light orange behind disturbance windows
    for (size_t i = 0; i < std::size(kSeriesColours); ++i) {
      pls.scol0(kFirstSeries + static_cast<int>(i), kSeriesColours[i][0], kSeriesColours[i][1], kSeriesColours[i][2]);
    }
    pls.ssub(1, static_cast<PLINT>(figure.panels.size()));
    pls.init();
    pls.schr(0.0, figure.panels.size() > 1 ? 0.8 : 1.0);
    try {
      const int panel_height = height / static_cast<int>(figure.panels.size());
      for (const PlotPanel& panel : figure.panels) draw_panel(pls, panel, path, width, panel_height);
    } catch (...) {
      std::error_code ignored;
      std::filesystem::remove(temporary, ignored);
      throw;
    }
  }  // ~plstream finishes the file
  std::error_code error;
  if (std::filesystem::file_size(temporary, error) == 0 || error) {
    // PLplot reports a failed write only on its own stderr; an empty image is never a plot.
    std::filesystem::remove(temporary, error);
    throw Error(path + ": PLplot wrote an empty file (" + std::to_string(width) + "x" + std::to_string(height) +
                " pixels, " + extension(format) + ")");
  }
  std::filesystem::rename(temporary, target, error);
  if (error) throw Error(path + ": cannot rename the rendered plot into place: " + error.message());
}

}  // namespace cartpole
