#include "src/app/report_command.h"

#include <cstdio>
#include <iostream>
#include <memory>

#include "cartpole/core/error.h"
#include "src/core/video_settings.h"
#include "src/report/campaign_report.h"
#include "src/report/run_report.h"
#include "src/app/argument_checks.h"

namespace cartpole {
namespace {

bool g_no_report = false;  // `campaign --no-report`, `campaign merge --no-report`

std::string size_text(std::size_t bytes) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.2f MB", static_cast<double>(bytes) / (1024.0 * 1024.0));
  return buffer;
}

void print_campaign_outcome(const CampaignReportOutcome& outcome) {
  std::printf("report     %s (%s; %d worst runs with plots, %d with video, %d re-run; %.1f s)\n", outcome.path.c_str(),
              size_text(outcome.bytes).c_str(), outcome.media_runs, outcome.videos, outcome.reran, outcome.seconds);
}

}  // namespace

void report_after_campaign(const std::string& directory, bool quiet) {
  if (g_no_report) return;
  try {
    const CampaignReportOutcome outcome = write_campaign_report(directory);
    if (!quiet) print_campaign_outcome(outcome);
  } catch (const Error& e) {
    std::fprintf(stderr, "note: %s/report.html not made: %s\n", directory.c_str(), e.what());
  }
}

void add_report_command(CLI::App& app) {
  auto run = std::make_shared<RunReportOptions>();
  auto run_directory = std::make_shared<std::string>();
  CLI::App* report = app.add_subcommand("report", "Write RUN_DIR/report.html: one self-contained page about a run");
  report->add_option("run_dir", *run_directory, "Run directory (from cartpole run --out)")->required();
  report->add_option("--golden,-g", run->golden, "Check the run against this golden file for the page")
      ->check(non_empty_path());
  report->add_option("--out,-o", run->out, "The page (default RUN_DIR/report.html)")
      ->check(non_empty_path());
  report->callback([run, run_directory] {
    if (!run->out.empty()) {
      require_parent_directory("--out", run->out);
      require_not_a_run_file("--out", run->out, *run_directory);
    }
    const ReportOutcome outcome = write_run_report(*run_directory, *run);
    std::printf("wrote %s (%s, %.1f s)\n", outcome.path.c_str(), size_text(outcome.bytes).c_str(), outcome.seconds);
    if (!outcome.problems.empty()) {
      // The page shows what could be read and notes the rest; a damaged run directory is still bad input.
      std::string message = *run_directory + ": damaged run directory (the page notes it):";
      for (const std::string& p : outcome.problems) message += "\n  " + p;
      throw Error(message);
    }
  });

  CLI::App* campaign = app.get_subcommand("campaign");  // add_campaign_command registered it
  campaign->add_flag("--no-report", g_no_report, "Do not write DIR/report.html at the end");
  campaign->get_subcommand("merge")->add_flag("--no-report", g_no_report, "Do not write DIR/report.html");
  auto options = std::make_shared<CampaignReportOptions>();
  auto directory = std::make_shared<std::string>();
  auto no_video = std::make_shared<bool>(false);
  CLI::App* campaign_report =
      campaign->add_subcommand("report", "(Re)write DIR/report.html: one self-contained page about the campaign");
  campaign_report->add_option("directory", *directory, "Campaign output directory")->required();
  campaign_report->add_option("--out,-o", options->out, "The page (default DIR/report.html)")
      ->check(non_empty_path());
  campaign_report->add_option("--worst", options->media_runs, "Worst runs shown with plots and video")
      ->check(whole_number_at_least(0))
      ->capture_default_str();
  campaign_report->add_flag("--no-video", *no_video, "Plots only for the worst runs, no videos");
  campaign_report->add_option("--threads", options->video_threads,
                              "Render threads per video, each with its own OSMesa context (default 1: llvmpipe already renders on every core)")
      ->check(whole_number_in(1, kMaxVideoThreads));
  campaign_report->callback([options, directory, no_video] {
    options->video = !*no_video;
    print_campaign_outcome(write_campaign_report(*directory, *options));
  });
}

}  // namespace cartpole
