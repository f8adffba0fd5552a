// `cartpole report RUN_DIR [--golden FILE] [--out FILE]`: RUN_DIR/report.html, one self-contained
// page about a run directory (src/report/run_report.h). Also registers, on the `campaign`
// command (add_campaign_command must run first), `cartpole campaign report DIR [--out FILE]
// [--worst N] [--no-video]` and the `--no-report` flag of `campaign` and `campaign merge`; the
// campaign command makes DIR/report.html through report_after_campaign().
#pragma once

#include <CLI/CLI.hpp>
#include <string>

namespace cartpole {

void add_report_command(CLI::App& app);

// After `cartpole campaign` / `campaign merge` wrote DIR/summary.json: DIR/report.html, unless
// --no-report was given. Prints one line unless `quiet`; a report that cannot be made is a note
// on stderr, never the campaign's failure.
void report_after_campaign(const std::string& directory, bool quiet);

}  // namespace cartpole
