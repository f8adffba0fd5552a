#include "src/report/campaign_report.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include "src/campaign/campaign_merge.h"
#include "cartpole/campaign/campaign_runner.h"
#include "src/campaign/run_evaluation.h"
#include "src/campaign/campaign_summary.h"
#include "src/campaign/run_verdict.h"
#include "cartpole/core/error.h"
#include "src/core/shell_words.h"
#include "src/io/atomic_file.h"
#include "src/io/json_file.h"
#include "src/report/charts.h"
#include "src/run/saved_run.h"
#include "src/core/number_format.h"
#include "src/report/media.h"
#include "src/report/run_sections.h"
#if CARTPOLE_WITH_RENDER
#include "render/run_video.h"
#include "src/scenario/scenario.h"
#endif

namespace cartpole {
namespace fs = std::filesystem;
using namespace report_detail;
using Json = nlohmann::ordered_json;

namespace {

std::string percent(double fraction) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.1f %%", 100.0 * fraction);
  return buffer;
}

std::string values_text(const Json& values) {
  std::string text;
  for (const auto& [key, value] : values.items()) {
    if (!text.empty()) text += "; ";
    text += key + " = " + json_scalar_text(value);
  }
  return text;
}

struct WorstRun {
  long long index = 0;
  bool compare = false;
  Json entry;
};

// Made from the run's index and configuration, never from summary.json's text (data read back):
// a command to copy into a shell, with the directory shell-quoted.
std::string reproduce_command(const WorstRun& run, const std::string& directory) {
  std::vector<std::string> show = {"cartpole", "campaign", "show", directory, "--run", std::to_string(run.index)};
  if (run.compare) show.emplace_back("--compare");
  return shell_command(show) + " > run.yaml && " +
         shell_command({"cartpole", "run", "run.yaml", "--out", "run_" + std::to_string(run.index)});
}

// One row per grid point of a search axis: its grid values and what its search found.
void write_searches(HtmlWriter& html, const Json& search) {
  html.element("p", "Boundary of " + search.value("key", std::string()) + " searched in [" +
                        json_scalar_text(search["lower"]) + ", " + json_scalar_text(search["upper"]) +
                        "] to a tolerance of " + json_scalar_text(search["tolerance"]) + ": a pre-scan of " +
                        json_scalar_text(search["prescan_points"]) + " values, then bisection (at most " +
                        json_scalar_text(search["probe_slots"]) + " runs per point).");
  html.open("table", {{"class", "searches"}}).open("thead").open("tr");
  for (const char* h : {"point", "values", "outcome", "direction", "final bracket", "boundary", "runs used"}) {
    html.element("th", h);
  }
  html.close().close().open("tbody");
  // Exact (a boundary is compared with others to its tolerance, which may be finer than 6 digits).
  const auto exact = [](const Json& number) { return format_double(number.get<double>()); };
  for (const Json& p : search["points"]) {
    const bool found = p.contains("boundary");
    html.open("tr")
        .element("td", json_scalar_text(p["point"]), {{"class", "num"}})
        .element("td", values_text(p.value("values", Json::object())))
        .element("td", p.value("outcome", std::string()) + (p.contains("message") ? ": " + p["message"].get<std::string>() : ""))
        .element("td", p.value("direction", std::string()))
        .element("td", found ? exact(p["lower"]) + " .. " + exact(p["upper"]) : "", {{"class", "num"}})
        .element("td", found ? exact(p["boundary"]) : "", {{"class", "num"}})
        .element("td", json_scalar_text(p["runs_used"]), {{"class", "num"}})
        .close();
  }
  html.close().close();
}

void write_pass_rates(HtmlWriter& html, const Json& summary, const std::vector<std::string>& configurations) {
  html.open("table").open("thead").open("tr");
  for (const char* h : {"configuration", "runs", "passed", "pass rate", "95 % Wilson interval", "statuses"}) html.element("th", h);
  html.close().close().open("tbody");
  for (const std::string& c : configurations) {
    const Json& s = summary[c];
    std::string statuses;
    for (const auto& [status, count] : s["statuses"].items()) {
      statuses += (statuses.empty() ? "" : ", ") + status + " " + json_scalar_text(count);
    }
    html.open("tr", {{"class", "pass-rate"}})
        .element("td", c)
        .element("td", json_scalar_text(s["runs"]), {{"class", "num"}})
        .element("td", json_scalar_text(s["passed"]), {{"class", "num"}})
        .element("td", percent(s["pass_rate"].get<double>()), {{"class", "num"}})
        .element("td", percent(s["pass_rate_95_wilson"][0].get<double>()) + " .. " +
                           percent(s["pass_rate_95_wilson"][1].get<double>()), {{"class", "num"}})
        .element("td", statuses)
        .close();
  }
  html.close().close();
}

void write_paired(HtmlWriter& html, const Json& paired) {
  html.element("p", "The same run index under both configurations (the same draws and seed): " +
                        json_scalar_text(paired["pairs"]) + " pairs.");
  html.open("table", {{"class", "paired"}}).open("thead").open("tr");
  html.element("th", "").element("th", "compare passes").element("th", "compare fails").close().close().open("tbody");
  html.open("tr").element("th", "base passes")
      .element("td", json_scalar_text(paired["both_pass"]), {{"class", "num"}})
      .element("td", json_scalar_text(paired["only_base_passes"]), {{"class", "num"}}).close();
  html.open("tr").element("th", "base fails")
      .element("td", json_scalar_text(paired["only_compare_passes"]), {{"class", "num"}})
      .element("td", json_scalar_text(paired["neither_passes"]), {{"class", "num"}}).close();
  html.close().close();
  html.element("h3", "Paired metric differences (compare − base)");
  html.open("table").open("thead").open("tr");
  for (const char* h : {"metric", "pairs", "mean", "p05", "median", "p95"}) html.element("th", h);
  html.close().close().open("tbody");
  for (const auto& [name, d] : paired["metric_differences_compare_minus_base"].items()) {
    if (d.value("count", 0) == 0) continue;
    html.open("tr").element("td", name).element("td", json_scalar_text(d["count"]), {{"class", "num"}});
    for (const char* k : {"mean", "p05", "median", "p95"}) {
      html.element("td", d.contains(k) ? json_scalar_text(d[k]) : "", {{"class", "num"}});
    }
    html.close();
  }
  html.close().close();
}

void write_metric_quantiles(HtmlWriter& html, const Json& summary, const std::string& configuration) {
  html.open("table").open("thead").open("tr");
  for (const char* h : {"metric", "count", "mean", "min", "p05", "median", "p95", "max"}) html.element("th", h);
  html.close().close().open("tbody");
  for (const auto& [name, m] : summary[configuration]["metrics"].items()) {
    if (m.value("count", 0) == 0) continue;
    html.open("tr").element("td", name).element("td", json_scalar_text(m["count"]), {{"class", "num"}});
    for (const char* k : {"mean", "min", "p05", "median", "p95", "max"}) {
      html.element("td", m.contains(k) ? json_scalar_text(m[k]) : "", {{"class", "num"}});
    }
    html.close();
  }
  html.close().close();
}

// One worst run's plots and video: from its kept run directory, else re-run now.
void write_worst_run_media(HtmlWriter& html, const WorstRun& worst, const std::string& directory,
                           const std::optional<Campaign>& campaign, const std::string& campaign_problem,
                           const CampaignReportOptions& options, const std::string& page_directory,
                           CampaignReportOutcome& outcome) {
  const std::string name = std::to_string(worst.index) + (worst.compare ? "_compare" : "");
  html.open("div", {{"class", "run-media"}, {"id", "run-" + name}});
  html.element("h3", "Run " + std::to_string(worst.index) + " (" + (worst.compare ? "compare" : "base") + "): " +
                         worst.entry.value("status", std::string("?")));
  html.open("p").text(values_text(worst.entry.value("values", Json::object()))).close();
  html.open("p").text("Reproduce: ").element("code", reproduce_command(worst, directory)).close();
  const TemporaryDirectory scratch("cartpole_report_run_");
  std::string run_directory = (fs::path(directory) / "runs" / name).string();
  try {
    if (fs::is_regular_file(fs::path(run_directory) / "telemetry.csv")) {
      write_note(html, "From the kept run directory " + run_directory + ".");
    } else if (worst.entry.value("status", std::string()) == kCrashedRunStatus) {
      // Its controller took its worker process down: re-run here, it would take this one.
      write_note(html, "Its worker process crashed (the signal is in the row's message); it is not re-run here. "
                       "Reproduce it with the command above.");
      html.close();
      return;
    } else if (campaign) {
      run_directory = (fs::path(scratch.path()) / "run").string();
      // A search probe's value is the one its row records (it follows from the earlier probes).
      std::string search_value;
      if (const CampaignAxis* search = campaign->search_axis()) {
        search_value = worst.entry.value("values", Json::object()).value(search->key, std::string());
      }
      const RunRecord record = evaluate_run(*campaign, plan_run(*campaign, worst.index, search_value), worst.compare,
                                            nullptr, run_directory, KeepTelemetry::all);
      if (!fs::is_regular_file(fs::path(run_directory) / "telemetry.csv")) {
        write_note(html, "Re-running it gave no telemetry (status " + record.status + (record.message.empty() ? "" : ": ") +
                             record.message + ").");
        html.close();
        return;
      }
      ++outcome.reran;
      write_note(html, "Re-run in-process for this page (the campaign kept no run directory for it).");
    } else {
      write_note(html, "No kept run directory and the run cannot be re-run: " + campaign_problem);
      html.close();
      return;
    }
    const Json metrics = read_json_file((fs::path(run_directory) / "metrics.json").string(), "the metrics of a run");
    html.open("details").element("summary", "metrics.json");
    write_metrics_table(html, metrics);
    html.close();
    const SavedRun saved = load_saved_run(run_directory);
    ++outcome.media_runs;
    try {
      write_plots(html, plot_images(saved.tape, saved.scenario.name + " run " + name, options.plot_width,
                                    options.plot_height));
    } catch (const Error& e) {
      write_note(html, std::string("No plots: ") + e.what());
    }
#if CARTPOLE_WITH_RENDER
    if (options.video) {
      try {
        VideoSettings settings = saved.scenario.outputs.video;
        settings.format = "mp4";
        settings.width = options.video_width;
        settings.height = options.video_height;
        settings.fps = options.video_fps;
        const std::string video = (fs::path(scratch.path()) / "video.mp4").string();
        const VideoStatistics made =
            write_run_video(saved.model, saved.disturbance_drawings, saved.scenario.name + " run " + name, saved.tape,
                            settings, video, nullptr,
                            options.video_threads > 0 ? options.video_threads : default_video_threads());
        std::string shown = video;
        if (fs::file_size(video) >= options.embed_video_limit) {
          const fs::path media = fs::path(page_directory) / "report_media";
          fs::create_directories(media);
          shown = (media / ("run_" + name + ".mp4")).string();
          fs::copy_file(video, shown, fs::copy_options::overwrite_existing);
        }
        write_video(html, shown, page_directory, options.embed_video_limit);
        write_note(html, video_provenance_text(made.frames, made.threads, made.gl_renderer));
        ++outcome.videos;
      } catch (const Error& e) {
        write_note(html, std::string("No video: ") + e.what());
      }
    }
#else
    (void)page_directory;
    write_note(html, "No video: this cartpole was built without rendering (CARTPOLE_WITH_RENDER=OFF).");
#endif
  } catch (const Error& e) {
    write_note(html, std::string("Cannot show this run: ") + e.what());
  }
  html.close();
}

}  // namespace

std::string campaign_report_html(const std::string& directory, const CampaignReportOptions& options,
                                 CampaignReportOutcome* outcome_out) {
  CampaignReportOutcome outcome;
  const CampaignDatabase database = CampaignDatabase::open_existing(directory);
  const Json summary = campaign_summary(database);
  const std::vector<RunRecord> records = database.records();
  const std::vector<std::string> keys = database.meta_lines("axes");
  // Each axis's kind as the database records it: grid axes are cut by their values on the maps.
  const std::vector<std::string> kinds = database.meta_lines("axis_kinds");
  std::vector<bool> grid;
  for (const std::string& kind : kinds) grid.push_back(kind == "grid");
  const bool has_compare = summary.contains("compare");
  std::vector<std::string> configurations = {"base"};
  if (has_compare) configurations.push_back("compare");
  const std::string page = options.out.empty() ? (fs::path(directory) / "report.html").string() : options.out;
  const std::string page_directory = fs::absolute(page).parent_path().string();

  // The campaign file, for re-running worst runs that were not kept.
  std::optional<Campaign> campaign;
  std::string campaign_problem;
  try {
    Campaign loaded = load_campaign(database.meta("file"));
    if (loaded.digest == database.meta("digest")) {
      campaign = std::move(loaded);
    } else {
      campaign_problem = "the campaign file " + database.meta("file") + " changed since the campaign ran";
    }
  } catch (const Error& e) {
    campaign_problem = e.what();
  }

  const std::string name = summary.value("campaign", std::string("?"));
  HtmlWriter html;
  open_page(html, "cartpole campaign report: " + name);
  html.element("h1", "Campaign report: " + name);
  html.element("p", summary.value("description", std::string()));
  html.open("table", {{"class", "kv"}});
  html.open("tr").element("th", "campaign file").open("td").element("code", summary.value("file", std::string())).close().close();
  html.open("tr").element("th", "digest (SHA-256 of the resolved campaign)").open("td")
      .element("code", summary.value("digest", std::string())).close().close();
  html.open("tr").element("th", "output directory").open("td")
      .element("code", fs::absolute(directory).lexically_normal().string()).close().close();
  html.open("tr").element("th", "runs").element("td", json_scalar_text(summary["runs_finished"]) + " finished of " +
                                                          json_scalar_text(summary["runs_planned"]) + " planned per configuration").close();
  std::string varied;
  for (size_t i = 0; i < keys.size(); ++i) {
    const bool random = kinds[i] != "grid" && kinds[i] != "search";
    varied += (i ? ", " : "") + keys[i] + " (" + kinds[i] + (random ? ", random" : "") + ")";
  }
  html.open("tr").element("th", "varied").element("td", varied.empty() ? "nothing" : varied).close();
  std::string criteria = "status in {";
  for (size_t i = 0; i < summary["pass_statuses"].size(); ++i) {
    criteria += (i ? ", " : "") + summary["pass_statuses"][i].get<std::string>();
  }
  criteria += "}";
  for (const Json& b : summary["pass_metrics"]) {
    criteria += "; " + (b.contains("min") ? json_scalar_text(b["min"]) + " <= " : std::string()) + b["metric"].get<std::string>() +
                (b.contains("max") ? " <= " + json_scalar_text(b["max"]) : std::string());
  }
  html.open("tr").element("th", "a run passes when").element("td", criteria).close();
  html.close();

  if (summary.contains("search")) {
    html.element("h2", "Boundary search");
    write_searches(html, summary["search"]);
  }
  html.element("h2", "Pass rate");
  write_pass_rates(html, summary, configurations);
  if (has_compare && summary.contains("paired")) {
    html.element("h3", "Paired outcomes");
    write_paired(html, summary["paired"]);
  }

  html.element("h2", "Pass/fail maps");
  const std::vector<std::pair<int, int>> pairs = map_pairs(grid);
  if (pairs.empty()) {
    write_note(html, "Nothing is varied: no map.");
  } else {
    const std::vector<MapAxis> axes = map_axes(records, keys, grid);
    if (keys.size() > 2) {
      write_note(html, "Each cell pools the runs over the axes not on the map. Random axes with many values are cut "
                       "into 10 equal-width bins of the drawn values.");
    }
    html.open("div", {{"class", "charts"}});
    for (const std::string& c : configurations) {
      std::vector<RunRecord> of;
      for (const RunRecord& r : records) {
        if (r.configuration == c) of.push_back(r);
      }
      for (const auto& [x, y] : pairs) {
        const MapAxis none;
        const PassMap map = compute_pass_map(of, axes[static_cast<size_t>(x)], y >= 0 ? axes[static_cast<size_t>(y)] : none);
        html.raw(pass_map_svg(map, c + ": pass fraction"));
      }
    }
    html.close();
  }

  html.element("h2", "Metric histograms");
  std::map<std::string, std::vector<HistogramBound>> bounds;
  for (const Json& b : summary["pass_metrics"]) {
    const std::string metric = b["metric"].get<std::string>();
    if (b.contains("min")) bounds[metric].push_back({b["min"].get<double>(), "min " + json_scalar_text(b["min"])});
    if (b.contains("max")) bounds[metric].push_back({b["max"].get<double>(), "max " + json_scalar_text(b["max"])});
  }
  html.open("div", {{"class", "charts"}});
  int histograms = 0;
  for (const std::string& metric : database.meta_lines("metrics")) {
    std::vector<std::vector<double>> series(configurations.size());
    size_t count = 0;
    for (const RunRecord& r : records) {
      const size_t k = r.configuration == "compare" ? 1 : 0;
      if (k >= series.size()) continue;
      for (const auto& [n, v] : r.metrics) {
        if (n == metric && v && std::isfinite(*v)) {
          series[k].push_back(*v);
          ++count;
        }
      }
    }
    if (count == 0) continue;
    std::vector<double> cover;
    for (const HistogramBound& b : bounds[metric]) cover.push_back(b.value);
    const Histogram h = compute_histogram(series, 20, cover);
    html.raw(histogram_svg(h, configurations, bounds[metric], metric, metric));
    ++histograms;
  }
  html.close();
  if (histograms == 0) write_note(html, "No metric has a value in any run.");
  for (const std::string& c : configurations) {
    html.open("details").element("summary", "Metric quantiles (" + c + ")");
    write_metric_quantiles(html, summary, c);
    html.close();
  }

  html.element("h2", "Worst runs");
  html.element("p", "From summary.json: for each pass criterion the runs farthest on its failing side, and the "
                    "first runs that failed. Each command reproduces the run alone.");
  std::vector<std::vector<WorstRun>> per_configuration(configurations.size());
  for (size_t k = 0; k < configurations.size(); ++k) {
    for (const auto& [criterion, list] : summary[configurations[k]]["worst"].items()) {
      for (const Json& entry : list) {
        Json e = entry;
        e["criterion"] = criterion;
        per_configuration[k].push_back({entry.value("run", 0LL), k == 1, e});
      }
    }
  }
  // The runs shown in full: the worst of each configuration in turn, each run once.
  std::vector<WorstRun> media_order;
  std::set<std::pair<long long, bool>> shown;
  std::vector<size_t> cursor(per_configuration.size(), 0);
  while (static_cast<int>(media_order.size()) < options.media_runs) {
    bool any = false;
    for (size_t k = 0; k < per_configuration.size(); ++k) {
      const std::vector<WorstRun>& list = per_configuration[k];
      while (cursor[k] < list.size() && shown.count({list[cursor[k]].index, list[cursor[k]].compare})) ++cursor[k];
      if (cursor[k] < list.size() && static_cast<int>(media_order.size()) < options.media_runs) {
        shown.insert({list[cursor[k]].index, list[cursor[k]].compare});
        media_order.push_back(list[cursor[k]++]);
        any = true;
      }
    }
    if (!any) break;
  }
  html.open("table", {{"class", "worst"}}).open("thead").open("tr");
  for (const char* h : {"configuration", "criterion", "run", "status", "value", "varied values", "reproduce"}) html.element("th", h);
  html.close().close().open("tbody");
  for (const std::vector<WorstRun>& list : per_configuration) {
    for (const WorstRun& w : list) {
      const std::string anchor = std::to_string(w.index) + (w.compare ? "_compare" : "");
      html.open("tr")
          .element("td", w.compare ? "compare" : "base")
          .element("td", w.entry.value("criterion", std::string()))
          .open("td", {{"class", "num"}});
      if (shown.count({w.index, w.compare})) {
        html.element("a", std::to_string(w.index), {{"href", "#run-" + anchor}});
      } else {
        html.text(std::to_string(w.index));
      }
      html.close()
          .element("td", w.entry.value("status", std::string()))
          .element("td", w.entry.contains("value") ? json_scalar_text(w.entry["value"]) : "", {{"class", "num"}})
          .element("td", values_text(w.entry.value("values", Json::object())))
          .open("td").element("code", reproduce_command(w, directory)).close()
          .close();
    }
  }
  html.close().close();
  html.element("h2", "The worst runs in full");
  if (media_order.empty()) write_note(html, "No run to show.");
  for (const WorstRun& w : media_order) {
    write_worst_run_media(html, w, directory, campaign, campaign_problem, options, page_directory, outcome);
  }
  html.element("p", "Made by cartpole campaign report; self-contained: it loads nothing from the network.",
               {{"class", "muted"}});
  if (outcome_out) *outcome_out = outcome;
  return html.finish();
}

namespace {

// The page must not replace what it is made from: the database and SQLite's files beside it, the
// summary, the lock, the kept runs and shards, the campaign file and its base scenario.
void require_not_an_input(const std::string& page, const std::string& directory) {
  if (page.empty()) return;
  const fs::path dir(directory);
  std::vector<std::pair<std::string, std::string>> inputs;  // path, what it is
  for (const char* file : {"campaign.sqlite", "campaign.sqlite-wal", "campaign.sqlite-shm", "campaign.sqlite-journal",
                           "summary.json", ".cartpole.lock"}) {
    inputs.emplace_back((dir / file).string(), std::string("the campaign's own ") + file);
  }
  try {
    const CampaignDatabase database = CampaignDatabase::open_existing(directory);
    inputs.emplace_back(database.meta("file"), "the campaign file");
    inputs.emplace_back(database.campaign().base, "the campaign's base scenario");
  } catch (const Error&) {
    // The report itself names what is wrong with the database.
  }
  for (const auto& [input, what] : inputs) {
    if (same_file_system_entry(page, input)) {
      throw Error("--out " + page + ": is " + what + " (" + input + "); a report never overwrites its inputs: write "
                  "it elsewhere");
    }
  }
  std::error_code error;
  const fs::path target = fs::weakly_canonical(fs::absolute(page), error);
  for (const char* folder : {"runs", "shards", "slurm"}) {
    const fs::path inside = fs::weakly_canonical(fs::absolute(dir / folder), error);
    if (error) continue;
    const auto [end, unused] = std::mismatch(inside.begin(), inside.end(), target.begin(), target.end());
    if (end == inside.end()) {
      throw Error("--out " + page + ": is inside the campaign's " + folder + "/ (its inputs): write it elsewhere");
    }
  }
}

}  // namespace

CampaignReportOutcome write_campaign_report(const std::string& directory, const CampaignReportOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  CampaignReportOutcome outcome;
  require_not_an_input(options.out, directory);
  const std::string text = campaign_report_html(directory, options, &outcome);
  outcome.path = options.out.empty() ? (fs::path(directory) / "report.html").string() : options.out;
  write_file_atomically(outcome.path, text);
  outcome.bytes = text.size();
  outcome.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return outcome;
}

}  // namespace cartpole
