#include "src/identify/identification_report.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "src/report/charts.h"
#include "src/report/html.h"
#include "src/report/media.h"

namespace cartpole::identify {
namespace {

using report_detail::open_page;
using report_detail::write_note;

constexpr double kZ95 = 1.959963984540054;
// Points per plotted curve: a 20 s log at 1 kHz is thinned to this many (every k-th sample).
constexpr size_t kMaxPlotPoints = 1500;

std::string n(double v) { return short_number(v); }

struct Curve {
  std::string name;
  std::string colour;
  const std::vector<double>* values;
};

// <svg class="time-series">: curves over t, a zero line when the range spans it, the axes' ranges
// as labels. Only the program's own numbers and escaped names go in.
std::string time_series_svg(const std::string& title, const std::string& unit, const std::vector<double>& t,
                            const std::vector<Curve>& curves) {
  const int width = 540, height = 220, left = 58, right = 10, top = 24, bottom = 30;
  double low = INFINITY, high = -INFINITY;
  for (const Curve& c : curves) {
    for (double v : *c.values) {
      if (std::isfinite(v)) low = std::min(low, v), high = std::max(high, v);
    }
  }
  if (!(low < high)) low -= 1.0, high += 1.0;
  const double t0 = t.empty() ? 0.0 : t.front(), t1 = t.empty() ? 1.0 : std::max(t.back(), t0 + 1e-9);
  const auto px = [&](double v) { return left + (width - left - right) * (v - t0) / (t1 - t0); };
  const auto py = [&](double v) { return top + (height - top - bottom) * (1.0 - (v - low) / (high - low)); };
  std::ostringstream s;
  s << "<svg class=\"time-series\" xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
    << "\" font-family=\"sans-serif\" font-size=\"11\">";
  s << "<text x=\"" << left << "\" y=\"14\" font-size=\"12\">" << html_escape(title) << "</text>";
  s << "<rect x=\"" << left << "\" y=\"" << top << "\" width=\"" << width - left - right << "\" height=\""
    << height - top - bottom << "\" fill=\"none\" stroke=\"#bbb\"/>";
  if (low < 0.0 && high > 0.0) {
    s << "<line x1=\"" << left << "\" x2=\"" << width - right << "\" y1=\"" << py(0.0) << "\" y2=\"" << py(0.0)
      << "\" stroke=\"#ddd\"/>";
  }
  const size_t stride = std::max<size_t>(1, (t.size() + kMaxPlotPoints - 1) / kMaxPlotPoints);
  int legend_x = width - right - 140;  // inside the plot's top right corner
  for (const Curve& c : curves) {
    s << "<polyline fill=\"none\" stroke=\"" << c.colour << "\" stroke-width=\"1\" points=\"";
    for (size_t i = 0; i < t.size() && i < c.values->size(); i += stride) {
      const double v = (*c.values)[i];
      if (std::isfinite(v)) s << px(t[i]) << "," << py(v) << " ";
    }
    s << "\"/>";
    s << "<text x=\"" << legend_x << "\" y=\"" << top + 12 << "\" fill=\"" << c.colour << "\">" << html_escape(c.name) << "</text>";
    legend_x += 7 * static_cast<int>(c.name.size()) + 14;
  }
  s << "<text x=\"4\" y=\"" << top + 8 << "\">" << n(high) << "</text>";
  s << "<text x=\"4\" y=\"" << height - bottom << "\">" << n(low) << "</text>";
  s << "<text x=\"4\" y=\"" << (top + height - bottom) / 2 << "\">" << html_escape(unit) << "</text>";
  s << "<text x=\"" << left << "\" y=\"" << height - 10 << "\">t = " << n(t0) << " s</text>";
  s << "<text x=\"" << width - right - 70 << "\" y=\"" << height - 10 << "\">" << n(t1) << " s</text>";
  s << "</svg>";
  return s.str();
}

std::vector<double> difference(const std::vector<double>& a, const std::vector<double>& b) {
  std::vector<double> d(std::min(a.size(), b.size()));
  for (size_t i = 0; i < d.size(); ++i) d[i] = a[i] - b[i];
  return d;
}

const char* role_text(const ParameterResult& p) {
  switch (p.role) {
    case ParameterResult::Role::fitted: return p.identifiable ? "fitted" : "fitted: NOT identifiable";
    case ParameterResult::Role::fixed: return "fixed (--fix)";
    case ParameterResult::Role::model: return "the model's";
  }
  return "";
}

void write_parameters(HtmlWriter& html, const IdentificationResult& r) {
  html.element("h2", "Parameters");
  html.open("table", {{"class", "parameters"}}).open("thead").open("tr");
  for (const char* h : {"parameter", "role", "value", "95 % interval", "± (relative)", "unit", "model value"}) html.element("th", h);
  html.close().close().open("tbody");
  for (const ParameterResult& p : r.parameters) {
    const ParameterInfo& pi = info(p.key);
    const bool measured = p.role == ParameterResult::Role::fitted && p.identifiable;
    const bool unseen = p.role == ParameterResult::Role::fitted && !p.identifiable;
    html.open("tr", {{"class", unseen ? "not-identifiable" : ""}}).element("td", pi.name).element("td", role_text(p), {{"class", unseen ? "fail" : ""}});
    if (unseen) {
      html.element("td", "not measured", {{"class", "fail"}}).element("td", "-").element("td", "-");
    } else {
      html.element("td", n(p.value), {{"class", "num"}});
      if (measured) {
        const double half = kZ95 * p.standard_error;
        html.element("td", n(p.value - half) + " .. " + n(p.value + half), {{"class", "num"}})
            .element("td", n(half) + (p.value != 0.0 ? " (" + n(100.0 * half / std::abs(p.value)) + " %)" : ""), {{"class", "num"}});
      } else {
        html.element("td", "-").element("td", "-");
      }
    }
    html.element("td", pi.unit).element("td", n(p.model_value), {{"class", "num"}}).close();
  }
  html.close().close();
  html.element("p", "Input delay: " + std::to_string(r.delay_steps) + " physics steps (" + n(r.delay_steps * r.physics_step) + " s)" +
                        (r.delay_searched ? ", searched" : r.delay_fixed ? ", fixed with --fix" : ", assumed"));
  bool any = false;
  for (const CombinationResult& c : r.combinations) any = any || c.involves_fitted;
  if (any) {
    html.element("h3", "Combinations the rigid-body equations depend on");
    html.open("table", {{"class", "combinations"}}).open("thead").open("tr");
    for (const char* h : {"combination", "value", "95 % interval", "unit"}) html.element("th", h);
    html.close().close().open("tbody");
    for (const CombinationResult& c : r.combinations) {
      if (!c.involves_fitted) continue;
      html.open("tr").element("td", c.name);
      if (c.determined) {
        const double half = kZ95 * c.standard_error;
        html.element("td", n(c.value), {{"class", "num"}}).element("td", n(c.value - half) + " .. " + n(c.value + half), {{"class", "num"}});
      } else {
        html.element("td", "not determined", {{"class", "fail"}}).element("td", "-");
      }
      html.element("td", c.unit).close();
    }
    html.close().close();
  }
  if (!r.notes.empty()) {
    html.element("h3", "Notes");
    html.open("ul", {{"class", "notes"}});
    for (const std::string& note : r.notes) html.element("li", note);
    html.close();
  }
}

void write_statistics(HtmlWriter& html, const IdentificationResult& r) {
  html.element("h2", "Statistics");
  html.element("p", "Covariance from the Jacobian at the optimum (segment states eliminated), times the weighted residual variance " +
                        n(r.residual_variance) + "; " + std::to_string(r.residuals) + " residuals in " + std::to_string(r.segments) +
                        " segments.");
  html.element("h3", "Correlation matrix of the fitted parameters");
  html.open("table", {{"class", "correlation"}}).open("thead").open("tr").element("th", "");
  for (ParameterKey k : r.fitted) html.element("th", info(k).name);
  html.close().close().open("tbody");
  for (size_t a = 0; a < r.fitted.size(); ++a) {
    html.open("tr").element("th", info(r.fitted[a]).name);
    for (size_t b = 0; b < r.fitted.size(); ++b) {
      const Eigen::Index i = static_cast<Eigen::Index>(a), j = static_cast<Eigen::Index>(b);
      const bool both = r.parameter(r.fitted[a]).identifiable && r.parameter(r.fitted[b]).identifiable;
      const double d = std::sqrt(r.covariance(i, i) * r.covariance(j, j));
      if (!both || !(d > 0.0)) {
        html.element("td", "-", {{"class", "muted"}});
        continue;
      }
      const double c = r.covariance(i, j) / d;
      // Strong correlations stand out: the shade grows with |c|.
      const int shade = static_cast<int>(255 - 120 * std::min(1.0, std::abs(c)));
      std::ostringstream colour;
      colour << "background:rgb(" << (c > 0 ? shade : 255) << "," << shade << "," << (c > 0 ? 255 : shade) << ")";
      char text[32];
      std::snprintf(text, sizeof text, "%+.3f", c);
      html.element("td", text, {{"class", "num"}, {"style", colour.str()}});
    }
    html.close();
  }
  html.close().close();
  std::string values;
  for (Eigen::Index i = 0; i < r.singular_values.size(); ++i) values += (i ? ", " : "") + n(r.singular_values[i]);
  html.open("p").text("Singular values of the scaled reduced Jacobian (largest first; a direction below 1e-5 of the largest is one the "
                      "data do not see): ").element("span", values, {{"class", "singular-values"}}).close();
}

void write_fit(HtmlWriter& html, const IdentificationResult& r) {
  html.element("h2", "Fit");
  html.open("table", {{"class", "kv"}});
  const auto row = [&](const std::string& k, const std::string& v) { html.open("tr").element("th", k).element("td", v).close(); };
  row("solver", std::to_string(r.iterations) + " Ceres iterations in " + n(r.solver_seconds) + " s (" + n(r.solver_cpu_seconds) +
                    " s CPU), " + n(r.iterations > 0 ? 1e3 * r.solver_seconds / r.iterations : 0.0) + " ms per iteration; " +
                    r.termination);
  row("residual RMS (the fit's smoothed friction)", "x " + n(r.sigma_x) + " m, θ " + n(r.sigma_theta) + " rad");
  row("residual RMS (exact Coulomb friction)", "x " + n(r.exact_sigma_x) + " m, θ " + n(r.exact_sigma_theta) + " rad");
  row("segments", std::to_string(r.segments) + (r.refined_segment_seconds > 0.0 ? " of about " + n(r.refined_segment_seconds) +
                                                   " s (the fit's " + n(r.segment_seconds) + " s segments joined for the refinement)"
                                             : " of about " + n(r.segment_seconds) + " s"));
  row("friction smoothing of the final fit", "tanh(v / " + n(r.cart_smoothing) + " m/s) cart, tanh(ω / " + n(r.pole_smoothing) + " rad/s) pole");
  html.close();
  if (!r.delay_trials.empty()) {
    html.element("h3", "Delay search");
    html.open("table", {{"class", "delay-trials"}}).open("thead").open("tr");
    for (const char* h : {"delay [steps]", "RMS x [m]", "RMS θ [rad]", "log-likelihood", "iterations"}) html.element("th", h);
    html.close().close().open("tbody");
    for (const DelayTrial& t : r.delay_trials) {
      html.open("tr", {{"class", t.steps == r.delay_steps ? "pass" : ""}})
          .element("td", std::to_string(t.steps), {{"class", "num"}})
          .element("td", n(t.sigma_x), {{"class", "num"}})
          .element("td", n(t.sigma_theta), {{"class", "num"}})
          .element("td", n(t.log_likelihood), {{"class", "num"}})
          .element("td", std::to_string(t.iterations), {{"class", "num"}})
          .close();
    }
    html.close().close();
  }
}

void write_experiment(HtmlWriter& html, const ExperimentResult& e) {
  html.element("h3", e.source);
  html.element("p", std::to_string(e.samples) + " samples every " + n(e.sample_interval) + " s (" + std::to_string(e.substeps) +
                        " physics steps each), gravity " + n(e.gravity) + " m/s².");
  html.open("table", {{"class", "replay"}}).open("thead").open("tr");
  for (const char* h : {"Bullet replay (open loop, recorded force)", "windows", "horizon [s]", "RMS θ [rad]", "RMS x [m]"}) html.element("th", h);
  html.close().close().open("tbody");
  for (const auto& [label, re] : {std::pair<const char*, const ReplayError&>{"identified model", e.replay_fitted},
                                  std::pair<const char*, const ReplayError&>{"--model as given", e.replay_given}}) {
    html.open("tr").element("td", label).element("td", std::to_string(re.windows), {{"class", "num"}})
        .element("td", n(re.horizon), {{"class", "num"}}).element("td", n(re.rms_theta), {{"class", "num"}})
        .element("td", n(re.rms_x), {{"class", "num"}}).close();
  }
  html.close().close();
  const std::vector<double> rx = difference(e.measured_x, e.predicted_x), rt = difference(e.measured_theta, e.predicted_theta);
  html.open("div", {{"class", "charts"}})
      .raw(time_series_svg("θ: measured and fitted model (each segment from its fitted start)", "rad", e.t,
                           {{"measured", "#4575b4", &e.measured_theta}, {"fitted", "#d73027", &e.predicted_theta}}))
      .raw(time_series_svg("x: measured and fitted model", "m", e.t,
                           {{"measured", "#4575b4", &e.measured_x}, {"fitted", "#d73027", &e.predicted_x}}))
      .raw(time_series_svg("θ residual (measured − fitted)", "rad", e.t, {{"residual", "#555555", &rt}}))
      .raw(time_series_svg("x residual (measured − fitted)", "m", e.t, {{"residual", "#555555", &rx}}))
      .close();
}

// The held-out logs (--holdout): each model's open-loop prediction error on a log the fit never saw.
void write_holdouts(HtmlWriter& html, const IdentificationResult& r) {
  if (r.holdouts.empty()) return;
  html.element("h2", "Held-out experiments");
  write_note(html, "Open-loop Bullet replay of each held-out log's recorded force over windows, each model starting from the "
                   "state it estimates from the window's first part; fitted / true is the acceptance ratio (within 2×).");
  for (const HoldoutResult& h : r.holdouts) {
    html.element("h3", h.source);
    html.open("table", {{"class", "holdout"}}).open("thead").open("tr");
    for (const char* head : {"model", "windows", "horizon [s]", "RMS θ [rad]", "RMS x [m]"}) html.element("th", head);
    html.close().close().open("tbody");
    auto row = [&](const std::string& label, const ReplayError& e) {
      html.open("tr").element("td", label).element("td", std::to_string(e.windows), {{"class", "num"}})
          .element("td", n(e.horizon), {{"class", "num"}}).element("td", n(e.rms_theta), {{"class", "num"}})
          .element("td", n(e.rms_x), {{"class", "num"}}).close();
    };
    row("identified model", h.fitted);
    row("--model as given", h.given);
    if (h.truth) row("true model", *h.truth);
    html.close().close();
    if (h.ratio_theta && h.ratio_x) {
      html.element("p", "fitted / true: θ " + n(*h.ratio_theta) + ", x " + n(*h.ratio_x) + ". The true model: " +
                            h.truth_description + ".");
    } else {
      html.element("p", "No true model: " + h.truth_description + ".");
    }
  }
}

}  // namespace

std::string identification_report_html(const IdentificationResult& r) {
  HtmlWriter html;
  open_page(html, "cartpole identify: " + r.model_path);
  html.element("h1", "System identification");
  html.open("p").text("Model ").element("code", r.model_path).text(", " + std::to_string(r.experiments.size()) + " experiment(s).").close();
  write_note(html, "The rigid-body equations depend on the masses only through M + m, m·l and J + m·l²: a parameter the data do not "
                   "determine is reported as not identifiable and never as a value. Intervals assume independent Gaussian "
                   "residuals (docs/identification.md, Statistics).");
  write_parameters(html, r);
  write_statistics(html, r);
  write_fit(html, r);
  html.element("h2", "Experiments");
  for (const ExperimentResult& e : r.experiments) write_experiment(html, e);
  write_holdouts(html, r);
  return html.finish();
}

}  // namespace cartpole::identify
