#include "src/report/run_report.h"

#include <chrono>
#include <filesystem>

#include "src/check/check_record.h"
#include "src/check/golden.h"
#include "cartpole/core/error.h"
#include "src/io/atomic_file.h"
#include "src/io/json_file.h"
#include "src/run/saved_run.h"
#include "src/report/media.h"
#include "src/report/run_sections.h"

namespace cartpole {
namespace fs = std::filesystem;
using namespace report_detail;

namespace report_detail {

void write_metrics_table(HtmlWriter& html, const nlohmann::ordered_json& metrics_document) {
  html.open("table").open("thead").open("tr").element("th", "metric").element("th", "value").close().close();
  html.open("tbody");
  if (metrics_document.contains("metrics") && metrics_document["metrics"].is_object()) {
    for (const auto& [name, value] : metrics_document["metrics"].items()) {
      html.open("tr").element("td", name).open("td", {{"class", value.is_number() ? "num" : ""}});
      write_json(html, value);
      html.close().close();
    }
  }
  if (metrics_document.contains("controller") && metrics_document["controller"].is_object()) {
    for (const auto& [name, value] : metrics_document["controller"].items()) {
      html.open("tr").element("td", "controller." + name).open("td", {{"class", value.is_number() ? "num" : ""}});
      write_json(html, value);
      html.close().close();
    }
  }
  html.close().close();
}

void write_golden_check(HtmlWriter& html, const nlohmann::ordered_json& check, const std::string& origin) {
  const bool passed = check.value("passed", false);
  html.open("p").text("Golden ").element("code", check.value("golden", std::string("?"))).text(" (" + origin + "): ");
  html.element("span", passed ? "PASS" : "FAIL (" + json_scalar_text(check.value("failures", nlohmann::ordered_json())) + " failed)",
               {{"class", passed ? "pass" : "fail"}});
  html.close();
  html.open("table").open("thead").open("tr");
  for (const char* h : {"metric", "actual", "expected", "tolerance", "deviation / allowed", "result", "reason"}) {
    html.element("th", h);
  }
  html.close().close().open("tbody");
  for (const auto& row : check.value("rows", nlohmann::ordered_json::array())) {
    const bool pass = row.value("pass", false);
    html.open("tr")
        .element("td", row.value("name", std::string()))
        .element("td", row.value("actual", std::string()), {{"class", "num"}})
        .element("td", row.value("expected", std::string()), {{"class", "num"}})
        .element("td", row.value("tolerance", std::string()))
        .element("td", row.contains("deviation") ? json_scalar_text(row["deviation"]) : "", {{"class", "num"}})
        .element("td", pass ? "PASS" : "FAIL", {{"class", pass ? "pass" : "fail"}})
        .element("td", row.value("message", std::string()))
        .close();
  }
  html.close().close();
}

void write_provenance(HtmlWriter& html, const nlohmann::ordered_json& run) {
  for (const auto& [key, title] : std::vector<std::pair<const char*, const char*>>{
           {"model_conventions", "Model conventions"},
           {"joint_dynamics", "Joint dynamics"},
           {"controller_nominal", "Controller nominal"}}) {
    html.element("h3", title);
    if (run.contains(key)) {
      write_json(html, run[key]);
    } else {
      write_note(html, std::string("run.json records no ") + key + ".");
    }
  }
  nlohmann::ordered_json rest = nlohmann::ordered_json::object();
  for (const auto& [key, value] : run.items()) {
    if (key != "model_conventions" && key != "joint_dynamics" && key != "controller_nominal") rest[key] = value;
  }
  html.element("h3", "Build, run and model files");
  write_json(html, rest);
}

}  // namespace report_detail

std::string run_report_html(const std::string& run_directory, const RunReportOptions& options,
                            std::vector<std::string>* problems) {
  auto problem = [problems](const std::string& what) {
    if (problems != nullptr) problems->push_back(what);
  };
  const fs::path dir(run_directory);
  const nlohmann::ordered_json metrics = read_run_metrics(run_directory);
  std::optional<nlohmann::ordered_json> run;
  std::string run_error;
  try {
    run = read_json_file((dir / "run.json").string(), "the run.json of a run directory");
  } catch (const Error& e) {
    run_error = e.what();
    problem(run_error);
  }
  const std::string scenario_name = run && run->contains("scenario") ? json_scalar_text((*run)["scenario"]) : dir.filename().string();
  const std::string page = options.out.empty() ? (dir / "report.html").string() : options.out;
  const std::string page_directory = fs::absolute(page).parent_path().string();

  HtmlWriter html;
  open_page(html, "cartpole run report: " + scenario_name);
  html.element("h1", "Run report: " + scenario_name);
  html.open("p").text("Run directory ").element("code", fs::absolute(dir).lexically_normal().string());
  html.text(". Files: ");
  bool first = true;
  for (const char* file : {"metrics.json", "run.json", "scenario.yaml", "telemetry.csv"}) {
    if (!fs::exists(dir / file)) continue;
    const std::string relative = fs::relative(fs::absolute(dir / file), page_directory).generic_string();
    if (!first) html.text(", ");
    first = false;
    html.element("a", file, {{"href", relative}});
  }
  html.text(".").close();

  html.element("h2", "Outcome");
  const std::string status = metrics.contains("status") ? json_scalar_text(metrics["status"]) : "?";
  html.open("p").text("Status ").element("span", status, {{"class", status == "completed" ? "pass" : "fail"}});
  if (metrics.contains("t_end")) html.text(" at t = " + json_scalar_text(metrics["t_end"]) + " s");
  if (metrics.contains("message") && !json_scalar_text(metrics["message"]).empty()) {
    html.text(": " + json_scalar_text(metrics["message"]));
  }
  html.text(".").close();

  html.element("h2", "Metrics (metrics.json)");
  write_metrics_table(html, metrics);

  html.element("h2", "Golden check");
  if (!options.golden.empty()) {
    const CheckReport report = check_run_directory(load_golden(options.golden), run_directory);
    write_golden_check(html, check_report_json(report), "checked when this page was made");
  } else {
    std::optional<nlohmann::ordered_json> recorded;
    try {
      recorded = recorded_check(run_directory);
    } catch (const Error& e) {
      write_note(html, e.what());
      problem(e.what());
    }
    if (recorded) {
      write_golden_check(html, *recorded, "kept in golden_check.json by cartpole check / cartpole run --check");
    } else {
      write_note(html, "No golden check was made for this run directory (no golden_check.json): check it with "
                       "`cartpole check RUN_DIR --golden FILE`, or make this page with `cartpole report RUN_DIR "
                       "--golden FILE`.");
    }
  }

  html.element("h2", "Plots");
  try {
    std::vector<std::pair<std::string, std::string>> images;
    if (fs::is_directory(dir / "plots")) images = plot_images_in((dir / "plots").string());
    if (!images.empty()) {
      write_note(html, "From " + (dir / "plots").string() + ".");
    } else {
      const SavedRun saved = load_saved_run(run_directory);
      images = plot_images(saved.tape, saved.scenario.name, options.plot_width, options.plot_height);
      write_note(html, "Drawn from telemetry.csv when this page was made (the run directory has no plots/).");
    }
    write_plots(html, images);
  } catch (const Error& e) {
    write_note(html, std::string("No plots: ") + e.what());
    problem(e.what());
  }

  html.element("h2", "Video");
  if (fs::is_regular_file(dir / "video.mp4")) {
    write_video(html, (dir / "video.mp4").string(), page_directory, options.embed_video_limit);
    const nlohmann::ordered_json* video = run && run->contains("video") ? &(*run)["video"] : nullptr;
    if (video != nullptr && video->is_object() && video->value("gl_renderer", nlohmann::ordered_json()).is_string() &&
        video->value("frames", nlohmann::ordered_json()).is_number_integer() &&
        video->value("render_threads", nlohmann::ordered_json()).is_number_integer()) {
      const nlohmann::ordered_json file = video->value("file", nlohmann::ordered_json());
      write_note(html, "run.json: " + (file.is_string() ? file.get<std::string>() : std::string("the video")) + ": " +
                           video_provenance_text((*video)["frames"].get<long>(), (*video)["render_threads"].get<int>(),
                                                 (*video)["gl_renderer"].get<std::string>()));
    } else {
      write_note(html, "run.json records no video (made before cartpole recorded one, or elsewhere): its GL "
                       "renderer is not known.");
    }
  } else {
    write_note(html, "No video.mp4 in this run directory: make one with `cartpole render RUN_DIR` (or `cartpole run "
                     "... --video`), then make this page again.");
  }

  html.element("h2", "Resolved scenario (scenario.yaml)");
  try {
    html.element("pre", read_binary_file((dir / "scenario.yaml").string()));
  } catch (const Error& e) {
    write_note(html, e.what());
    problem(e.what());
  }

  html.element("h2", "Provenance (run.json)");
  if (run) {
    write_provenance(html, *run);
  } else {
    write_note(html, run_error);
  }
  html.element("p", "Made by cartpole report; self-contained: it loads nothing from the network.", {{"class", "muted"}});
  return html.finish();
}

ReportOutcome write_run_report(const std::string& run_directory, const RunReportOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  ReportOutcome outcome;
  outcome.path = options.out.empty() ? (fs::path(run_directory) / "report.html").string() : options.out;
  const std::string text = run_report_html(run_directory, options, &outcome.problems);
  write_file_atomically(outcome.path, text);
  outcome.bytes = text.size();
  outcome.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return outcome;
}

}  // namespace cartpole
