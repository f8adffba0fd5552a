// DIR/report.html for a campaign output directory: one self-contained page (no network, no
// script; inline CSS and SVG, images and small videos as data: URIs) made from DIR/campaign.sqlite:
// the campaign's name, description, file and digest; per configuration the pass rate with its
// 95 % Wilson interval (and the paired table with compare); the pass/fail maps (SVG heatmaps over
// pairs of varied axes, cells coloured by pass fraction); one histogram per metric with values
// (pass bounds drawn); the worst runs of summary.json with the command that reproduces each; and
// for the first few of them their paper-figure plots and a short video, from the kept run
// directory DIR/runs/<index>[_compare]/ when there, else re-run in-process from the campaign file
// (which must still have the campaign's digest).
#pragma once

#include <cstddef>
#include <string>

#include "src/report/run_report.h"

namespace cartpole {

struct CampaignReportOptions {
  std::string out;        // the page; default DIR/report.html
  int media_runs = 3;     // worst runs shown with plots (and video)
  bool video = true;      // render their videos (builds with render/ only)
  int video_width = 320, video_height = 240;
  double video_fps = 15.0;
  int video_threads = 0;  // render threads per video; 0: default_video_threads()
  int plot_width = 900, plot_height = 540;
  std::size_t embed_video_limit = 5u * 1024u * 1024u;  // bytes; a larger video goes to DIR/report_media/
};

struct CampaignReportOutcome : ReportOutcome {
  int media_runs = 0;     // worst runs shown with plots
  int videos = 0;         // of which with a video
  int reran = 0;          // of which re-run in-process (no kept run directory)
};

// Throws cartpole::Error when DIR holds no campaign database; a worst run that cannot be shown
// (campaign file changed or gone, an invalid draw) becomes a note on the page.
CampaignReportOutcome write_campaign_report(const std::string& directory, const CampaignReportOptions& options = {});

std::string campaign_report_html(const std::string& directory, const CampaignReportOptions& options,
                                 CampaignReportOutcome* outcome = nullptr);

}  // namespace cartpole
