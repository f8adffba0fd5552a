// The charts of the report pages as inline SVG, computed here without any plotting library: the
// pass/fail map of a campaign over two varied axes (a heatmap whose cells are grid values or bins
// of drawn values, coloured by the pass fraction of the runs in the cell) and metric histograms
// with the pass bounds drawn as lines. The computations are separate from the drawing so tests
// can check them.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "src/campaign/campaign_database.h"

namespace cartpole {

// How one varied axis is cut into the cells of a map.
struct MapAxis {
  std::string key;
  enum class Cut {
    values_in_order,   // one cell per distinct value, in order of first appearance (grid axes)
    values_numeric,    // one cell per distinct value, ordered by number (numeric choices)
    bins,              // `bins` equal-width bins from the lowest to the highest drawn value
  } cut = Cut::values_in_order;
  int bins = 10;
};

struct MapCell {
  long long runs = 0;
  long long passed = 0;
  double pass_fraction() const { return runs > 0 ? static_cast<double>(passed) / static_cast<double>(runs) : 0.0; }
};

struct PassMap {
  std::string configuration;
  MapAxis x, y;
  std::vector<std::string> x_labels, y_labels;  // a value's YAML text, or a bin's "low..high"
  std::vector<std::vector<MapCell>> cells;      // [y][x]
  long long pooled_axes = 0;                    // other varied axes whose runs each cell pools
};

// The cell of each record on both axes, and the runs and passes per cell (y.key empty: one row).
// A record without a value for an axis is left out. Throws cartpole::Error when a binned axis has
// a value that is not a number.
PassMap compute_pass_map(const std::vector<RunRecord>& records, const MapAxis& x, const MapAxis& y);

// One cut per axis: a grid axis by its values in order; a random axis by its values (sorted when
// all are numbers) when it takes at most `max_distinct` distinct values, else in `bins` bins
// (non-numeric values: by value). `grid[i]` says whether keys[i] is a grid axis.
std::vector<MapAxis> map_axes(const std::vector<RunRecord>& records, const std::vector<std::string>& keys,
                              const std::vector<bool>& grid, size_t max_distinct = 12, int bins = 10);

// The pairs (x, y) of axis indices to map: every pair of grid axes when there are two or more, else
// every pair of axes; with one axis, (0, -1): a one-row map over it. None without axes.
std::vector<std::pair<int, int>> map_pairs(const std::vector<bool>& grid);

struct Histogram {
  double low = 0.0, high = 1.0;              // the range the bins cover
  std::vector<std::vector<long long>> counts;  // [series][bin]
  double bin_width() const;
};

// Equal-width bins over the finite values of every series (and each `cover` value that lies within
// one data span of it, so a nearby bound shows). All-equal values get a unit-wide range around them.
// Non-finite values are not counted. Throws cartpole::Error for bins < 1.
Histogram compute_histogram(const std::vector<std::vector<double>>& series, int bins,
                            const std::vector<double>& cover = {});

struct HistogramBound {
  double value = 0.0;
  std::string label;  // "max 0.3"
};

// <svg class="heatmap">: cells, "passed/runs" in each, axis labels with the values, a legend.
std::string pass_map_svg(const PassMap& map, const std::string& title);

// <svg class="histogram">: one colour per series (overlaid), bounds as dashed vertical lines (a
// bound off the chart is named at the edge it lies beyond).
std::string histogram_svg(const Histogram& histogram, const std::vector<std::string>& series_names,
                          const std::vector<HistogramBound>& bounds, const std::string& title,
                          const std::string& x_label);

// Colour of a pass fraction, red (0) through yellow (0.5) to green (1), as "#rrggbb".
std::string pass_colour(double fraction);

// "%.4g" of a number.
std::string short_number(double value);

}  // namespace cartpole
