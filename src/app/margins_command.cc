#include "src/app/override_files.h"
#include "src/app/margins_command.h"

#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "src/campaign/campaign_merge.h"
#include "cartpole/core/error.h"
#include "src/core/number_format.h"
#include "src/core/shell_words.h"
#include "src/io/atomic_file.h"
#include "src/margins/margins_output.h"
#include "src/app/argument_checks.h"
#include "src/app/interruption.h"

namespace cartpole {
namespace {

namespace fs = std::filesystem;

struct MarginsOptions {
  std::string scenario;
  std::string out;
  std::vector<std::string> only;
  double tolerance = 0.01;
  int workers = 1;
  std::vector<std::string> overrides;
  std::vector<std::string> brackets;
  std::string pass = "status";
  int prescan = 5;
  std::string region;
  int rays = 32;
  int region_grid = 9;
  std::string region_extent;
};

// "a,b" -> {a, b}; throws naming the option.
std::pair<std::string, std::string> two_words(const std::string& option, const std::string& text,
                                              const std::string& example) {
  const size_t comma = text.find(',');
  if (comma == std::string::npos || text.find(',', comma + 1) != std::string::npos || comma == 0 ||
      comma + 1 == text.size()) {
    throw Error(option + ": expected two comma-separated values such as " + example + ", got '" + text + "'");
  }
  return {text.substr(0, comma), text.substr(comma + 1)};
}

double number_in(const std::string& option, const std::string& text) {
  try {
    size_t used = 0;
    const double v = std::stod(text, &used);
    if (used == text.size() && std::isfinite(v)) return v;
  } catch (const std::exception&) {
  }
  throw Error(option + ": expected a number, got '" + text + "'");
}

std::map<std::string, std::pair<double, double>> parse_brackets(const std::vector<std::string>& texts) {
  std::map<std::string, std::pair<double, double>> out;
  for (const std::string& t : texts) {
    const size_t eq = t.find('='), colon = t.find(':', eq == std::string::npos ? 0 : eq);
    if (eq == std::string::npos || eq == 0 || colon == std::string::npos) {
      throw Error("--bracket: expected NAME=LOWER:UPPER such as delay=0:0.1, got '" + t + "'");
    }
    out[t.substr(0, eq)] = {number_in("--bracket " + t.substr(0, eq), t.substr(eq + 1, colon - eq - 1)),
                            number_in("--bracket " + t.substr(0, eq), t.substr(colon + 1))};
  }
  return out;
}

// The command line that made the outputs, for the summary and the page.
std::string command_line(const MarginsOptions& o) {
  std::vector<std::string> w = {"cartpole", "margins", o.scenario, "--out", o.out};
  for (const std::string& n : o.only) w.insert(w.end(), {"--only", n});
  w.insert(w.end(), {"--tolerance", format_double(o.tolerance), "--pass", o.pass});
  for (const std::string& s : o.overrides) w.insert(w.end(), {"--set", s});
  for (const std::string& b : o.brackets) w.insert(w.end(), {"--bracket", b});
  if (!o.region.empty()) {
    w.insert(w.end(), {"--region", o.region, "--rays", std::to_string(o.rays), "--region-grid",
                       std::to_string(o.region_grid)});
    if (!o.region_extent.empty()) w.insert(w.end(), {"--region-extent", o.region_extent});
  }
  return shell_command(w);
}

void run_margins(const MarginsOptions& o) {
  if (!(o.tolerance > 0.0 && o.tolerance < 0.5)) {
    throw Error("--tolerance: expected a fraction of the bracket above 0 and below 0.5, got " + format_double(o.tolerance));
  }
  require_not_a_run_directory("--out", o.out);
  const MarginRuns runs(o.scenario, o.overrides, pass_criterion_from_string(o.pass, "--pass"), &interruption_flag());
  // A bad scenario or --set has failed in MarginRuns (it compiles the base), before any directory is made.
  const bool margins_wanted = o.region.empty() || !o.only.empty();
  RegionSettings region_settings;
  if (!o.region.empty()) {
    const auto [a, b] = two_words("--region", o.region, "theta,theta_dot");
    check_region_keys(a, b);
    region_settings.key_a = a;
    region_settings.key_b = b;
    if (!o.region_extent.empty()) {
      const auto [ea, eb] = two_words("--region-extent", o.region_extent, "1.2,4");
      region_settings.extent_a = number_in("--region-extent", ea);
      region_settings.extent_b = number_in("--region-extent", eb);
    }
    region_settings.rays = o.rays;
    region_settings.grid = o.region_grid;
    region_settings.tolerance = o.tolerance;
    region_settings.prescan_points = o.prescan;
    region_settings.workers = o.workers;
  }
  std::optional<MarginStudy> study;
  if (margins_wanted) {
    MarginStudySettings settings;
    settings.tolerance = o.tolerance;
    settings.workers = o.workers;
    settings.prescan_points = o.prescan;
    settings.only = o.only;
    settings.brackets = parse_brackets(o.brackets);
    settings.out = o.out;
    study = run_margin_study(runs, settings);
  } else if (!o.brackets.empty()) {
    throw Error("--bracket: only with margins to search (--region alone searches the region; add --only NAMES)");
  }
  std::optional<RegionOfAttraction> region;
  if (!o.region.empty()) region = find_region_of_attraction(runs, region_settings);
  const MarginStudy* s = study ? &*study : nullptr;
  const RegionOfAttraction* r = region ? &*region : nullptr;
  // Nothing found at all is a refusal, and nothing is written; a search that found no boundary
  // beside others that did is a result (its row says which end gave what).
  if (s != nullptr && r == nullptr) {
    std::vector<std::string> refused;
    for (const MarginRow& row : s->rows) {
      if (row.search.outcome != BoundaryOutcome::found) refused.push_back(row.knob.name + ": " + row.search.message);
    }
    if (refused.size() == s->rows.size()) {
      std::string text = std::to_string(refused.size()) + " of " + std::to_string(s->rows.size()) +
                         " margin searches found no boundary, so nothing was written (--bracket NAME=LOWER:UPPER sets "
                         "another bracket):";
      for (const std::string& line : refused) text += "\n  " + line;
      throw Error(text);
    }
  }
  const std::string command = command_line(o);
  fs::create_directories(o.out);
  write_file_atomically((fs::path(o.out) / "summary.json").string(), margins_summary_json(s, r, o.scenario, command).dump(2) + "\n");
  write_file_atomically((fs::path(o.out) / "report.html").string(), margins_report_html(s, r, o.scenario, command));
  std::cout << margins_table(s, r) << "outputs: " << o.out << "/{summary.json, report.html}\n";
}

}  // namespace

void add_margins_command(CLI::App& app) {
  auto o = std::make_shared<MarginsOptions>();
  CLI::App* command = app.add_subcommand(
      "margins", "Robustness margins (delay, gain, mismatch, noise, friction, disturbances) measured on the engine "
                 "beside the linear prediction, and the region of attraction");
  command->add_option("scenario", o->scenario, "Scenario file (YAML)")->required()->check(one_line_path());
  command->add_option("--out,-o", o->out, "Output directory (created if missing)")
      ->required()
      ->check(non_empty_path())
      ->check(one_line_path());
  command->add_option("--only", o->only, "Search only these margins (names: see the table; repeatable)");
  command->add_option("--tolerance", o->tolerance, "Search tolerance as a fraction of each bracket")->capture_default_str();
  command->add_option("--workers,-j", o->workers, "Runs at once (threads)")->check(whole_number_in(1, 4096))->capture_default_str();
  command->add_option("--set", o->overrides, "Override a scenario value for every run: key.path=value (repeatable)");
  command->add_option("--bracket", o->brackets, "Replace a margin's bracket: NAME=LOWER:UPPER (repeatable)");
  command->add_option("--pass", o->pass, "Pass criterion: status (the run completes) or decaying (and |theta| dies out)")
      ->check(one_of({"status", "decaying"}))
      ->capture_default_str();
  command->add_option("--prescan", o->prescan, "Points of each search's coarse pre-scan, ends included")
      ->check(whole_number_in(2, 100))
      ->capture_default_str();
  command->add_option("--region", o->region, "Region of attraction in two initial-state keys, e.g. theta,theta_dot");
  command->add_option("--rays", o->rays, "Rays of the region search")->check(whole_number_in(3, 4096))->capture_default_str();
  command->add_option("--region-grid", o->region_grid, "Points a side of the region's pass map (0: none)")
      ->check(whole_number_in(0, 200))
      ->capture_default_str();
  command->add_option("--region-extent", o->region_extent, "Half-widths of the region plane: EA,EB (default per key)");
  command->callback([o] {
    o->overrides = expand_override_files(o->overrides);
    run_margins(*o);
  });
}

}  // namespace cartpole
