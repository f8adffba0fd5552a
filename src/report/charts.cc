#include "src/report/charts.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <sstream>

#include "cartpole/core/error.h"
#include "src/report/html.h"

namespace cartpole {
namespace {

constexpr const char* kFont = "font-family=\"sans-serif\"";

std::optional<double> number_of(const std::string& text) {
  const size_t begin = text.find_first_not_of(" \t");
  if (begin == std::string::npos) return std::nullopt;
  const std::string trimmed = text.substr(begin, text.find_last_not_of(" \t") - begin + 1);
  char* end = nullptr;
  const double v = std::strtod(trimmed.c_str(), &end);
  if (end != trimmed.c_str() + trimmed.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

const std::string* value_of(const RunRecord& r, const std::string& key) {
  for (const auto& [k, v] : r.values) {
    if (k == key) return &v;
  }
  return nullptr;
}

// Cuts one axis: the labels of its cells and, for each record, its cell (-1: left out).
struct Cut {
  std::vector<std::string> labels;
  std::vector<int> cell;  // per record
};

Cut cut_axis(const std::vector<RunRecord>& records, const MapAxis& axis) {
  Cut cut;
  cut.cell.assign(records.size(), -1);
  if (axis.key.empty()) {
    cut.labels = {""};
    cut.cell.assign(records.size(), 0);
    return cut;
  }
  if (axis.cut == MapAxis::Cut::bins) {
    if (axis.bins < 1) throw Error("map axis " + axis.key + ": expected at least 1 bin, got " + std::to_string(axis.bins));
    std::vector<std::optional<double>> values(records.size());
    double low = HUGE_VAL, high = -HUGE_VAL;
    for (size_t i = 0; i < records.size(); ++i) {
      const std::string* text = value_of(records[i], axis.key);
      if (!text) continue;
      values[i] = number_of(*text);
      if (!values[i]) throw Error("map axis " + axis.key + ": run " + std::to_string(records[i].index) +
                                  " has the value '" + *text + "', not a number, on an axis cut into bins");
      low = std::min(low, *values[i]);
      high = std::max(high, *values[i]);
    }
    if (low > high) return cut;  // no values
    const int bins = high > low ? axis.bins : 1;
    const double width = high > low ? (high - low) / bins : 0.0;
    for (int b = 0; b < bins; ++b) {
      cut.labels.push_back(bins == 1 ? short_number(low)
                                     : short_number(low + b * width) + ".." + short_number(low + (b + 1) * width));
    }
    for (size_t i = 0; i < records.size(); ++i) {
      if (!values[i]) continue;
      const int b = width > 0 ? static_cast<int>(std::floor((*values[i] - low) / width)) : 0;
      cut.cell[i] = std::clamp(b, 0, bins - 1);
    }
    return cut;
  }
  std::vector<std::string> distinct;
  for (const RunRecord& r : records) {
    const std::string* text = value_of(r, axis.key);
    if (text && std::find(distinct.begin(), distinct.end(), *text) == distinct.end()) distinct.push_back(*text);
  }
  if (axis.cut == MapAxis::Cut::values_numeric &&
      std::all_of(distinct.begin(), distinct.end(), [](const std::string& t) { return number_of(t).has_value(); })) {
    std::stable_sort(distinct.begin(), distinct.end(),
                     [](const std::string& a, const std::string& b) { return *number_of(a) < *number_of(b); });
  }
  cut.labels = distinct;
  for (size_t i = 0; i < records.size(); ++i) {
    const std::string* text = value_of(records[i], axis.key);
    if (text) cut.cell[i] = static_cast<int>(std::find(distinct.begin(), distinct.end(), *text) - distinct.begin());
  }
  return cut;
}

// A tick label: a number by %.4g (the full value is in the tooltip), other text cut to `length`.
std::string truncated(const std::string& text, size_t length) {
  if (const std::optional<double> v = number_of(text)) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.4g", *v);
    if (std::string(buffer).size() < text.size()) return buffer;
  }
  if (text.size() <= length) return text;
  return text.substr(0, length - 2) + "..";
}

std::string number_text(double v, const char* format) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, v);
  return buffer;
}

std::string px(double v) { return number_text(v, "%.1f"); }

}  // namespace

std::string short_number(double value) { return number_text(value, "%.4g"); }

std::string pass_colour(double fraction) {
  // Red #d73027 -> yellow #fee08b -> green #1a9850.
  const double f = std::clamp(fraction, 0.0, 1.0);
  const double a[3] = {215, 48, 39}, m[3] = {254, 224, 139}, b[3] = {26, 152, 80};
  int c[3];
  for (int i = 0; i < 3; ++i) {
    const double v = f < 0.5 ? a[i] + (m[i] - a[i]) * (f / 0.5) : m[i] + (b[i] - m[i]) * ((f - 0.5) / 0.5);
    c[i] = static_cast<int>(std::lround(v));
  }
  char buffer[8];
  std::snprintf(buffer, sizeof buffer, "#%02x%02x%02x", c[0], c[1], c[2]);
  return buffer;
}

std::vector<MapAxis> map_axes(const std::vector<RunRecord>& records, const std::vector<std::string>& keys,
                              const std::vector<bool>& grid, size_t max_distinct, int bins) {
  std::vector<MapAxis> axes;
  for (size_t i = 0; i < keys.size(); ++i) {
    MapAxis axis;
    axis.key = keys[i];
    axis.bins = bins;
    if (i < grid.size() && grid[i]) {
      axis.cut = MapAxis::Cut::values_in_order;
    } else {
      std::vector<std::string> distinct;
      bool numeric = true;
      for (const RunRecord& r : records) {
        const std::string* text = value_of(r, keys[i]);
        if (!text) continue;
        numeric = numeric && number_of(*text).has_value();
        if (std::find(distinct.begin(), distinct.end(), *text) == distinct.end()) distinct.push_back(*text);
      }
      axis.cut = numeric && distinct.size() > max_distinct ? MapAxis::Cut::bins : MapAxis::Cut::values_numeric;
    }
    axes.push_back(axis);
  }
  return axes;
}

std::vector<std::pair<int, int>> map_pairs(const std::vector<bool>& grid) {
  std::vector<int> chosen;
  for (size_t i = 0; i < grid.size(); ++i) {
    if (grid[i]) chosen.push_back(static_cast<int>(i));
  }
  if (chosen.size() < 2) {
    chosen.clear();
    for (size_t i = 0; i < grid.size(); ++i) chosen.push_back(static_cast<int>(i));
  }
  std::vector<std::pair<int, int>> pairs;
  if (chosen.size() == 1) pairs.emplace_back(chosen[0], -1);
  for (size_t a = 0; a < chosen.size(); ++a) {
    for (size_t b = a + 1; b < chosen.size(); ++b) pairs.emplace_back(chosen[a], chosen[b]);
  }
  return pairs;
}

PassMap compute_pass_map(const std::vector<RunRecord>& records, const MapAxis& x, const MapAxis& y) {
  PassMap map;
  map.x = x;
  map.y = y;
  if (!records.empty()) map.configuration = records.front().configuration;
  const Cut cx = cut_axis(records, x), cy = cut_axis(records, y);
  map.x_labels = cx.labels;
  map.y_labels = cy.labels;
  map.cells.assign(cy.labels.size(), std::vector<MapCell>(cx.labels.size()));
  for (size_t i = 0; i < records.size(); ++i) {
    if (cx.cell[i] < 0 || cy.cell[i] < 0) continue;
    MapCell& cell = map.cells[static_cast<size_t>(cy.cell[i])][static_cast<size_t>(cx.cell[i])];
    ++cell.runs;
    if (records[i].passed) ++cell.passed;
  }
  return map;
}

double Histogram::bin_width() const {
  const size_t bins = counts.empty() ? 1 : std::max<size_t>(1, counts.front().size());
  return (high - low) / static_cast<double>(bins);
}

Histogram compute_histogram(const std::vector<std::vector<double>>& series, int bins, const std::vector<double>& cover) {
  if (bins < 1) throw Error("histogram: expected at least 1 bin, got " + std::to_string(bins));
  double low = HUGE_VAL, high = -HUGE_VAL;
  for (const auto& values : series) {
    for (const double v : values) {
      if (!std::isfinite(v)) continue;
      low = std::min(low, v);
      high = std::max(high, v);
    }
  }
  Histogram h;
  if (low > high) {  // no finite value
    low = 0.0;
    high = 1.0;
  }
  const double span = high - low;
  for (const double c : cover) {
    if (std::isfinite(c) && c >= low - span && c <= high + span) {
      low = std::min(low, c);
      high = std::max(high, c);
    }
  }
  if (!(high > low)) {
    const double half = low != 0.0 ? std::abs(low) * 0.05 : 0.5;
    low -= half;
    high += half;
  }
  h.low = low;
  h.high = high;
  const double width = (high - low) / bins;
  for (const auto& values : series) {
    std::vector<long long> counts(static_cast<size_t>(bins), 0);
    for (const double v : values) {
      if (!std::isfinite(v)) continue;
      const int b = std::clamp(static_cast<int>(std::floor((v - low) / width)), 0, bins - 1);
      ++counts[static_cast<size_t>(b)];
    }
    h.counts.push_back(counts);
  }
  return h;
}

std::string pass_map_svg(const PassMap& map, const std::string& title) {
  constexpr double kCellW = 58, kCellH = 30, kChar = 6.6;
  constexpr size_t kLabelChars = 26;
  const size_t nx = map.x_labels.size(), ny = map.y_labels.size();
  size_t y_chars = 0, x_chars = 0;
  for (const std::string& l : map.y_labels) y_chars = std::max(y_chars, truncated(l, kLabelChars).size());
  for (const std::string& l : map.x_labels) x_chars = std::max(x_chars, truncated(l, kLabelChars).size());
  const bool one_row = map.y.key.empty();
  const double left = 20 + (one_row ? 0 : 24 + kChar * static_cast<double>(y_chars));
  const double top = 60;
  const double plot_w = kCellW * static_cast<double>(nx), plot_h = kCellH * static_cast<double>(ny);
  const double labels_bottom = top + plot_h + 16 + 0.72 * kChar * static_cast<double>(x_chars);
  const double x_title_y = labels_bottom + 16;
  const double legend_x = left + plot_w + 30;
  const double y_key_width = one_row ? 0.0 : 10 + 7.2 * static_cast<double>(map.y.key.size());
  const double width = std::max({legend_x + 110, 20 + 8.0 * static_cast<double>(title.size()), y_key_width + 10,
                                 left + plot_w / 2 + 3.6 * static_cast<double>(map.x.key.size()) + 10});
  const double height = std::max(x_title_y + 10, top + 160);
  std::ostringstream s;
  s << "<svg class=\"heatmap\" xmlns=\"http://www.w3.org/2000/svg\" width=\"" << px(width) << "\" height=\""
    << px(height) << "\" viewBox=\"0 0 " << px(width) << ' ' << px(height) << "\" role=\"img\" aria-label=\""
    << html_escape(title) << "\">";
  s << "<text x=\"10\" y=\"20\" " << kFont << " font-size=\"14\" font-weight=\"bold\">" << html_escape(title)
    << "</text>";
  for (size_t j = 0; j < ny; ++j) {
    // Row 0 at the bottom, like a y axis.
    const double y0 = top + plot_h - kCellH * static_cast<double>(j + 1);
    for (size_t i = 0; i < nx; ++i) {
      const MapCell& c = map.cells[j][i];
      const double x0 = left + kCellW * static_cast<double>(i);
      const std::string fill = c.runs > 0 ? pass_colour(c.pass_fraction()) : "#e0e0e0";
      std::string tip = map.x.key + " = " + map.x_labels[i];
      if (!one_row) tip += ", " + map.y.key + " = " + map.y_labels[j];
      tip += c.runs > 0 ? ": " + std::to_string(c.passed) + " of " + std::to_string(c.runs) + " runs pass"
                        : ": no runs";
      s << "<g><title>" << html_escape(tip) << "</title><rect class=\"cell\" x=\"" << px(x0) << "\" y=\"" << px(y0)
        << "\" width=\"" << px(kCellW) << "\" height=\"" << px(kCellH) << "\" fill=\"" << fill
        << "\" stroke=\"#ffffff\" stroke-width=\"1\"/>";
      s << "<text x=\"" << px(x0 + kCellW / 2) << "\" y=\"" << px(y0 + kCellH / 2 + 4) << "\" " << kFont
        << " font-size=\"11\" text-anchor=\"middle\" fill=\"" << (c.runs > 0 && c.pass_fraction() < 0.2 ? "#ffffff" : "#111111")
        << "\">" << (c.runs > 0 ? std::to_string(c.passed) + "/" + std::to_string(c.runs) : "-") << "</text></g>";
    }
    if (!one_row) {
      s << "<text x=\"" << px(left - 6) << "\" y=\"" << px(y0 + kCellH / 2 + 4) << "\" " << kFont
        << " font-size=\"11\" text-anchor=\"end\"><title>" << html_escape(map.y_labels[j]) << "</title>"
        << html_escape(truncated(map.y_labels[j], kLabelChars)) << "</text>";
    }
  }
  for (size_t i = 0; i < nx; ++i) {
    const double cx = left + kCellW * (static_cast<double>(i) + 0.5), cy = top + plot_h + 12;
    s << "<text x=\"" << px(cx) << "\" y=\"" << px(cy) << "\" " << kFont
      << " font-size=\"11\" text-anchor=\"end\" transform=\"rotate(-40 " << px(cx) << ' ' << px(cy) << ")\"><title>"
      << html_escape(map.x_labels[i]) << "</title>" << html_escape(truncated(map.x_labels[i], kLabelChars))
      << "</text>";
  }
  // Axis titles.
  s << "<text class=\"x-key\" x=\"" << px(left + plot_w / 2) << "\" y=\"" << px(x_title_y) << "\" " << kFont
    << " font-size=\"12\" text-anchor=\"middle\" font-weight=\"bold\">" << html_escape(map.x.key) << "</text>";
  if (!one_row) {  // the y key above the column of y values, with an arrow: values grow upward
    s << "<text class=\"y-key\" x=\"10\" y=\"" << px(top - 20) << "\" " << kFont
      << " font-size=\"12\" font-weight=\"bold\">" << html_escape(map.y.key) << " \u2191</text>";
  }
  // Legend: pass fraction 100 % at the top.
  s << "<text x=\"" << px(legend_x) << "\" y=\"" << px(top - 6) << "\" " << kFont
    << " font-size=\"11\">pass fraction</text>";
  constexpr int kSteps = 10;
  for (int k = 0; k < kSteps; ++k) {
    const double f = 1.0 - (k + 0.5) / kSteps;
    s << "<rect x=\"" << px(legend_x) << "\" y=\"" << px(top + 10.0 * k) << "\" width=\"16\" height=\"10\" fill=\""
      << pass_colour(f) << "\"/>";
  }
  for (const auto& [f, label] : std::vector<std::pair<double, const char*>>{{1.0, "100 %"}, {0.5, "50 %"}, {0.0, "0 %"}}) {
    s << "<text x=\"" << px(legend_x + 22) << "\" y=\"" << px(top + 100.0 * (1.0 - f) + 4) << "\" " << kFont
      << " font-size=\"10\">" << label << "</text>";
  }
  s << "<rect x=\"" << px(legend_x) << "\" y=\"" << px(top + 112) << "\" width=\"16\" height=\"10\" fill=\"#e0e0e0\"/>"
    << "<text x=\"" << px(legend_x + 22) << "\" y=\"" << px(top + 121) << "\" " << kFont
    << " font-size=\"10\">no runs</text>";
  s << "<text x=\"" << px(legend_x) << "\" y=\"" << px(top + 140) << "\" " << kFont
    << " font-size=\"10\">cell: passed/runs</text>";
  s << "</svg>";
  return s.str();
}

std::string histogram_svg(const Histogram& histogram, const std::vector<std::string>& series_names,
                          const std::vector<HistogramBound>& bounds, const std::string& title,
                          const std::string& x_label) {
  constexpr double kW = 440, kH = 250, kLeft = 48, kRight = 16, kTop = 34, kBottom = 46;
  static const char* kColours[] = {"#4575b4", "#f46d43", "#66bd63", "#984ea3"};
  const double plot_w = kW - kLeft - kRight, plot_h = kH - kTop - kBottom;
  long long peak = 1;
  for (const auto& c : histogram.counts) {
    for (const long long n : c) peak = std::max(peak, n);
  }
  const size_t bins = histogram.counts.empty() ? 0 : histogram.counts.front().size();
  auto x_of = [&](double v) { return kLeft + (v - histogram.low) / (histogram.high - histogram.low) * plot_w; };
  auto y_of = [&](double n) { return kTop + plot_h - n / static_cast<double>(peak) * plot_h; };
  std::ostringstream s;
  s << "<svg class=\"histogram\" xmlns=\"http://www.w3.org/2000/svg\" width=\"" << px(kW) << "\" height=\"" << px(kH)
    << "\" viewBox=\"0 0 " << px(kW) << ' ' << px(kH) << "\" role=\"img\" aria-label=\"" << html_escape(title) << "\">";
  s << "<text x=\"8\" y=\"18\" " << kFont << " font-size=\"13\" font-weight=\"bold\">" << html_escape(title)
    << "</text>";
  s << "<rect x=\"" << px(kLeft) << "\" y=\"" << px(kTop) << "\" width=\"" << px(plot_w) << "\" height=\""
    << px(plot_h) << "\" fill=\"#fafafa\" stroke=\"#999999\"/>";
  const double bar_w = bins > 0 ? plot_w / static_cast<double>(bins) : plot_w;
  for (size_t k = 0; k < histogram.counts.size(); ++k) {
    const char* colour = kColours[k % 4];
    for (size_t b = 0; b < bins; ++b) {
      const long long n = histogram.counts[k][b];
      if (n == 0) continue;
      const double x0 = kLeft + bar_w * static_cast<double>(b), y0 = y_of(static_cast<double>(n));
      const std::string name = k < series_names.size() ? series_names[k] : "series " + std::to_string(k + 1);
      const double lo = histogram.low + histogram.bin_width() * static_cast<double>(b);
      s << "<rect x=\"" << px(x0 + 1) << "\" y=\"" << px(y0) << "\" width=\"" << px(std::max(1.0, bar_w - 2))
        << "\" height=\"" << px(kTop + plot_h - y0) << "\" fill=\"" << colour << "\" fill-opacity=\"0.55\"><title>"
        << html_escape(name + ": " + std::to_string(n) + " runs in [" + short_number(lo) + ", " +
                       short_number(lo + histogram.bin_width()) + ")")
        << "</title></rect>";
    }
  }
  // Axes: counts 0 and peak, five value ticks.
  for (const long long n : {0LL, peak}) {
    s << "<text x=\"" << px(kLeft - 4) << "\" y=\"" << px(y_of(static_cast<double>(n)) + 4) << "\" " << kFont
      << " font-size=\"10\" text-anchor=\"end\">" << n << "</text>";
  }
  s << "<text x=\"12\" y=\"" << px(kTop + plot_h / 2) << "\" " << kFont
    << " font-size=\"10\" text-anchor=\"middle\" transform=\"rotate(-90 12 " << px(kTop + plot_h / 2)
    << ")\">runs</text>";
  for (int t = 0; t <= 4; ++t) {
    const double v = histogram.low + (histogram.high - histogram.low) * t / 4.0;
    s << "<line x1=\"" << px(x_of(v)) << "\" y1=\"" << px(kTop + plot_h) << "\" x2=\"" << px(x_of(v)) << "\" y2=\""
      << px(kTop + plot_h + 4) << "\" stroke=\"#666666\"/><text x=\"" << px(x_of(v)) << "\" y=\""
      << px(kTop + plot_h + 16) << "\" " << kFont << " font-size=\"10\" text-anchor=\"middle\">" << short_number(v)
      << "</text>";
  }
  s << "<text x=\"" << px(kLeft + plot_w / 2) << "\" y=\"" << px(kH - 6) << "\" " << kFont
    << " font-size=\"11\" text-anchor=\"middle\">" << html_escape(x_label) << "</text>";
  for (const HistogramBound& bound : bounds) {
    if (bound.value < histogram.low || bound.value > histogram.high) {
      const bool right = bound.value > histogram.high;
      s << "<text x=\"" << px(right ? kLeft + plot_w - 4 : kLeft + 4) << "\" y=\"" << px(kTop + 12) << "\" " << kFont
        << " font-size=\"10\" fill=\"#b2182b\" text-anchor=\"" << (right ? "end" : "start") << "\">"
        << html_escape(bound.label + (right ? " (off the chart) \u2192" : " \u2190 (off the chart)")) << "</text>";
      continue;
    }
    const double x = x_of(bound.value);
    s << "<line class=\"bound\" x1=\"" << px(x) << "\" y1=\"" << px(kTop) << "\" x2=\"" << px(x) << "\" y2=\""
      << px(kTop + plot_h) << "\" stroke=\"#b2182b\" stroke-width=\"2\" stroke-dasharray=\"5,3\"/><text x=\""
      << px(x + 3) << "\" y=\"" << px(kTop + 12) << "\" " << kFont << " font-size=\"10\" fill=\"#b2182b\">"
      << html_escape(bound.label) << "</text>";
  }
  if (series_names.size() > 1) {
    for (size_t k = 0; k < series_names.size(); ++k) {
      const double y = 12 + 12.0 * static_cast<double>(k);
      s << "<rect x=\"" << px(kW - 120) << "\" y=\"" << px(y - 8) << "\" width=\"10\" height=\"10\" fill=\""
        << kColours[k % 4] << "\" fill-opacity=\"0.55\"/><text x=\"" << px(kW - 106) << "\" y=\"" << px(y + 1)
        << "\" " << kFont << " font-size=\"10\">" << html_escape(series_names[k]) << "</text>";
    }
  }
  s << "</svg>";
  return s.str();
}

}  // namespace cartpole
