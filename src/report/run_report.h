// `cartpole report RUN_DIR`: RUN_DIR/report.html, one self-contained page about one run directory
// (no network, no script): the status and metrics (metrics.json), the golden check (checked now
// against RunReportOptions::golden, else the one `cartpole check` / `cartpole run --check` kept in
// RUN_DIR/golden_check.json, else a note that none was made), the paper-figure plots as PNG data
// URIs (RUN_DIR/plots/*.png when there, else drawn now from telemetry.csv), the video
// (RUN_DIR/video.mp4 embedded when under 5 MB, else linked relatively; a note when absent), the
// resolved scenario (scenario.yaml) and run.json's provenance (model conventions, joint dynamics,
// controller nominal, build and run).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace cartpole {

struct RunReportOptions {
  std::string golden;  // check the run against this golden file now (its result is not kept)
  std::string out;     // the page; default RUN_DIR/report.html
  int plot_width = 900, plot_height = 540;
  std::size_t embed_video_limit = 5u * 1024u * 1024u;  // bytes; a larger video is linked
};

struct ReportOutcome {
  std::string path;
  std::size_t bytes = 0;
  double seconds = 0.0;               // wall time to make it
  std::vector<std::string> problems;  // the run directory's damaged parts, each noted on the page
};

// The page as text. Throws cartpole::Error when RUN_DIR has no readable metrics.json; every
// other missing or unreadable part becomes a note on the page, and an unreadable one (a damaged
// run.json, telemetry.csv, scenario.yaml, model copy or golden_check.json, not an absent video or
// check) is also added to `problems`, which `cartpole report` turns into exit 1.
std::string run_report_html(const std::string& run_directory, const RunReportOptions& options = {},
                            std::vector<std::string>* problems = nullptr);

// Writes the page atomically.
ReportOutcome write_run_report(const std::string& run_directory, const RunReportOptions& options = {});

}  // namespace cartpole
