// A figure as data (panels of x-y series with labels and shaded x-intervals) and its rendering
// through PLplot to PNG (pngcairo) or SVG (svg), written atomically: PLplot renders to a temporary
// name in the target directory, which is then renamed over the target.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace cartpole {

struct PlotSeries {
  std::vector<double> x;
  std::vector<double> y;
};

struct PlotPanel {
  std::string title;
  std::string x_label;  // with unit, e.g. "t [s]"
  std::string y_label;
  std::vector<PlotSeries> series;                  // drawn in colour order
  std::vector<std::pair<double, double>> shaded_x;  // [start, end) intervals shaded behind the data
};

struct Figure {
  std::vector<PlotPanel> panels;  // stacked top to bottom
};

enum class PlotFormat { png, svg };

std::string extension(PlotFormat format);  // "png", "svg"

// The points of `series` a renderer needs at the given data units per pixel: a point is kept
// when it moved at least half a pixel along either axis since the last kept one; the last point is
// always kept. Fast transients keep every row, flat stretches collapse.
PlotSeries simplified_for_pixels(const PlotSeries& series, double x_per_pixel, double y_per_pixel);

inline constexpr int kMinPlotPixels = 16;
inline constexpr int kMaxPlotPixels = 8192;

// Renders `figure` to `path` at width × height pixels (SVG: the same size in px). Throws
// cartpole::Error naming the path for a size outside kMinPlotPixels..kMaxPlotPixels a side, an
// unwritable directory, a panel without data or an empty result; the file appears only when
// complete (written beside it, then moved into place).
void render_figure(const Figure& figure, const std::string& path, PlotFormat format, int width, int height);

}  // namespace cartpole
