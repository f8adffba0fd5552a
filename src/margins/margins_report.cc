// DIR/report.html of `cartpole margins` (margins_output.h): self-contained, inline SVG.
#include <algorithm>
#include <cmath>
#include <sstream>

#include "src/margins/margins_output.h"
#include "src/report/charts.h"
#include "src/report/html.h"
#include "src/report/media.h"

namespace cartpole {
namespace {

using report_detail::open_page;
using report_detail::write_note;

std::string n(double v) { return short_number(v); }

// One row per margin with a boundary: the measured value as a bar with the tolerance as a
// whisker, the predicted one as a second bar, each row on its own scale (the units differ).
std::string bars_svg(const MarginStudy& study) {
  std::vector<const MarginRow*> rows;
  for (const MarginRow& r : study.rows) {
    if (r.search.outcome == BoundaryOutcome::found) rows.push_back(&r);
  }
  const int row_height = 46, left = 150, width = 720, bar_width = 480;
  std::ostringstream s;
  s << "<svg class=\"margin-bars\" xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\""
    << 40 + row_height * static_cast<int>(rows.size()) << "\" font-family=\"sans-serif\" font-size=\"12\">";
  s << "<text x=\"" << left << "\" y=\"16\">measured (blue, tolerance as whisker) and predicted (orange)</text>";
  int y = 30;
  for (const MarginRow* r : rows) {
    const double measured = r->search.boundary();
    const double top = std::max({measured + r->tolerance, r->predicted.value_or(0.0), 1e-300}) * 1.15;
    auto x = [&](double v) { return left + bar_width * std::clamp(v / top, 0.0, 1.0); };
    s << "<text x=\"4\" y=\"" << y + 16 << "\">" << html_escape(r->knob.name + " [" + r->knob.unit + "]") << "</text>";
    s << "<rect x=\"" << left << "\" y=\"" << y << "\" width=\"" << x(measured) - left
      << "\" height=\"16\" fill=\"#4575b4\"/>";
    s << "<line x1=\"" << x(measured - r->tolerance) << "\" x2=\"" << x(measured + r->tolerance) << "\" y1=\"" << y + 8
      << "\" y2=\"" << y + 8 << "\" stroke=\"#000\" stroke-width=\"2\"/>";
    s << "<text x=\"" << x(measured + r->tolerance) + 6 << "\" y=\"" << y + 13 << "\">" << n(measured) << " ± "
      << n(r->tolerance) << "</text>";
    if (r->predicted) {
      s << "<rect x=\"" << left << "\" y=\"" << y + 19 << "\" width=\"" << x(*r->predicted) - left
        << "\" height=\"12\" fill=\"#f46d43\"/>";
      s << "<text x=\"" << x(*r->predicted) + 6 << "\" y=\"" << y + 30 << "\">" << n(*r->predicted) << "</text>";
    }
    y += row_height;
  }
  s << "</svg>";
  return s.str();
}

// The pass map as coloured squares, the searched polygon and the Lyapunov estimate on top.
std::string region_svg(const RegionOfAttraction& region) {
  const int size = 460, pad = 50;
  auto px = [&](double a) { return pad + size * (a / region.extent_a + 1.0) / 2.0; };
  auto py = [&](double b) { return pad + size * (1.0 - (b / region.extent_b + 1.0) / 2.0); };
  std::ostringstream s;
  s << "<svg class=\"region\" xmlns=\"http://www.w3.org/2000/svg\" width=\"" << size + 2 * pad << "\" height=\""
    << size + 2 * pad << "\" font-family=\"sans-serif\" font-size=\"12\">";
  if (region.grid >= 2) {
    const double cell = static_cast<double>(size) / (region.grid - 1);
    for (const RegionCell& c : region.cells) {
      s << "<rect x=\"" << px(c.a) - cell / 2 << "\" y=\"" << py(c.b) - cell / 2 << "\" width=\"" << cell
        << "\" height=\"" << cell << "\" fill=\"" << pass_colour(c.passed ? 1.0 : 0.0) << "\" fill-opacity=\"0.35\"/>";
    }
  }
  s << "<rect x=\"" << pad << "\" y=\"" << pad << "\" width=\"" << size << "\" height=\"" << size
    << "\" fill=\"none\" stroke=\"#888\"/>";
  auto polygon = [&](const std::vector<std::pair<double, double>>& points, const std::string& style) {
    s << "<polygon points=\"";
    for (const auto& [a, b] : points) s << px(a) << "," << py(b) << " ";
    s << "\" " << style << "/>";
  };
  std::vector<std::pair<double, double>> searched;
  for (const RegionRay& r : region.rays) searched.emplace_back(r.a, r.b);
  polygon(searched, "fill=\"none\" stroke=\"#08306b\" stroke-width=\"2\"");
  if (region.lyapunov) {
    std::vector<std::pair<double, double>> estimate;
    const int a = initial_state_index(region.key_a), b = initial_state_index(region.key_b);
    for (int i = 0; i < 180; ++i) {
      const double angle = 2.0 * 3.14159265358979323846 * i / 180;
      const double da = region.extent_a * std::cos(angle), db = region.extent_b * std::sin(angle);
      const double r = lyapunov_radius(*region.lyapunov, Eigen::Vector4d::Zero(), a, b, da, db);
      estimate.emplace_back(r * da, r * db);
    }
    polygon(estimate, "fill=\"none\" stroke=\"#984ea3\" stroke-width=\"2\" stroke-dasharray=\"6,4\"");
  }
  s << "<text x=\"" << pad << "\" y=\"" << size + pad + 30 << "\">" << html_escape(region.key_a) << " from "
    << n(-region.extent_a) << " to " << n(region.extent_a) << "</text>";
  s << "<text x=\"10\" y=\"" << pad - 10 << "\">" << html_escape(region.key_b) << " from " << n(-region.extent_b)
    << " to " << n(region.extent_b) << "</text>";
  s << "</svg>";
  return s.str();
}

void write_predicted(HtmlWriter& html, const PredictedMargins& p) {
  html.element("h2", "Predicted margins (linear loop)");
  if (p.unavailable) {
    write_note(html, "No prediction: " + *p.unavailable);
    return;
  }
  const LoopMargins& m = p.margins;
  html.open("table", {{"class", "kv"}});
  auto row = [&](const std::string& k, const std::string& v) { html.open("tr").element("th", k).element("td", v).close(); };
  row("control period", n(p.loop.period) + " s (zero-order hold)");
  row("gain K (F = -K s)", n(p.gain[0]) + ", " + n(p.gain[1]) + ", " + n(p.gain[2]) + ", " + n(p.gain[3]));
  row("gain margins", n(m.gain_down) + " .. " + (m.gain_up ? n(*m.gain_up) : "inf"));
  row("phase margin", m.phase_margin_deg ? n(*m.phase_margin_deg) + " deg at " + n(*m.phase_crossover) + " rad/s" : "none");
  row("delay margin", m.delay_margin ? n(*m.delay_margin) + " s" : "none");
  row("disk margin", "alpha " + n(m.disk_alpha) + ": gain " + n(m.disk_gain_low) + " .. " + n(m.disk_gain_high) +
                         ", phase ±" + n(m.disk_phase_deg) + " deg");
  html.close();
  if (!p.assumptions.empty()) {
    html.element("p", "What the scenario has that the linear analysis leaves out:");
    html.open("ul");
    for (const std::string& a : p.assumptions) html.element("li", a);
    html.close();
  }
}

void write_study(HtmlWriter& html, const MarginStudy& study) {
  write_predicted(html, study.predicted);
  html.element("h2", "Measured margins (boundary searches on the engine)");
  html.element("p", "Pass criterion: " + to_string(study.criterion) + "; tolerance " + n(study.tolerance_fraction) +
                        " of each bracket; " + std::to_string(study.runs) + " runs.");
  html.open("table").open("thead").open("tr");
  for (const char* h : {"margin", "meaning", "bracket", "measured", "predicted", "tolerance", "agrees", "runs"}) {
    html.element("th", h);
  }
  html.close().close().open("tbody");
  for (const MarginRow& r : study.rows) {
    const bool found = r.search.outcome == BoundaryOutcome::found;
    html.open("tr").element("td", r.knob.name).element("td", r.knob.meaning)
        .element("td", n(r.lower) + " .. " + n(r.upper) + " " + r.knob.unit)
        .element("td", found ? n(r.search.boundary()) : r.search.message, {{"class", found ? "num" : "fail"}})
        .element("td", r.predicted ? n(*r.predicted) : r.predicted_note, {{"class", r.predicted ? "num" : "muted"}})
        .element("td", n(r.tolerance), {{"class", "num"}});
    if (r.agrees) {
      html.element("td", *r.agrees ? "yes" : "no", {{"class", *r.agrees ? "pass" : "fail"}});
    } else {
      html.element("td", "-");
    }
    html.element("td", std::to_string(r.runs.size()), {{"class", "num"}}).close();
  }
  html.close().close();
  if (const auto phase = phase_margin_from_measured_delay(study)) {
    html.element("p", "Phase margin implied by the measured delay margin at the predicted crossover (" +
                          n(*study.predicted.margins.delay_crossover) + " rad/s): " + n(*phase) + " deg (predicted " +
                          n(*study.predicted.margins.phase_margin_deg) + " deg).");
  }
  html.open("div", {{"class", "charts"}}).raw(bars_svg(study)).close();
  for (const MarginRow& r : study.rows) {
    if (r.violations.empty()) continue;
    html.element("h3", r.knob.name + ": measured and predicted differ by more than the tolerance");
    html.open("ul");
    for (const std::string& v : r.violations) html.element("li", v);
    html.close();
  }
  html.element("h2", "Reproducing the boundary runs");
  std::string commands;
  for (const MarginRow& r : study.rows) {
    if (r.search.outcome != BoundaryOutcome::found) continue;
    commands += "# " + r.knob.name + ": passes at " + n(r.search.pass_value) + "\n" + r.pass_command + "\n";
    commands += "# " + r.knob.name + ": fails at " + n(r.search.fail_value) + "\n" + r.fail_command + "\n";
  }
  html.element("pre", commands);
}

}  // namespace

std::string margins_report_html(const MarginStudy* study, const RegionOfAttraction* region,
                                const std::string& scenario_file, const std::string& command) {
  HtmlWriter html;
  const std::string name = study != nullptr ? study->scenario_name : scenario_file;
  open_page(html, "cartpole margins: " + name);
  html.element("h1", "Margins: " + name);
  html.open("p").text("Scenario ").element("code", scenario_file).text("; made by ").element("code", command).close();
  if (study != nullptr) write_study(html, *study);
  if (region != nullptr) {
    html.element("h2", "Region of attraction in (" + region->key_a + ", " + region->key_b + ")");
    html.element("p", "Boundary along " + std::to_string(region->rays.size()) + " rays from the upright (solid), over a " +
                          std::to_string(region->grid) + " × " + std::to_string(region->grid) +
                          " pass map (green passes, red fails)" +
                          (region->lyapunov ? "; dashed: the LQR's Lyapunov estimate {s^T P s <= " +
                                                  n(region->lyapunov->level) + "}"
                                            : "") +
                          ". " + std::to_string(region->runs) + " runs.");
    html.open("div", {{"class", "charts"}}).raw(region_svg(*region)).close();
    std::size_t not_monotone = 0;
    for (const RegionRay& r : region->rays) not_monotone += r.search.outcome == BoundaryOutcome::not_monotone;
    if (not_monotone > 0) {
      write_note(html, std::to_string(not_monotone) + " rays are not monotone (the region is not star-shaped there): "
                       "the polygon takes the first change from the upright.");
    }
  }
  return html.finish();
}

}  // namespace cartpole
