#include "src/app/override_files.h"
#include "src/app/campaign_command.h"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include "src/campaign/campaign_merge.h"
#include "cartpole/campaign/campaign_runner.h"
#include "src/campaign/run_evaluation.h"
#include "src/campaign/campaign_summary.h"
#include "src/campaign/slurm_submission.h"
#include "cartpole/core/error.h"
#include "src/core/interrupted.h"
#include "src/core/shell_words.h"
#include "src/core/number_format.h"
#include "cartpole/core/name_lists.h"
#include "src/app/argument_checks.h"
#include "src/app/interruption.h"
#include "src/app/report_command.h"
#include "src/app/shard_list.h"
#include "src/scenario/scenario.h"

namespace cartpole {
namespace {

struct CampaignOptions {
  std::string file;
  std::string out;
  std::vector<std::string> overrides;  // --set, of the base scenario
  int workers = 0;
  std::string shard = "1/1";
  std::string keep = "failures";
  std::string isolation;  // empty: chosen by the campaign's controllers
  bool quiet = false;
  bool slurm = false;
  bool dry_run = false;
  SlurmOptions slurm_options;
};

void parse_shard(const std::string& text, int& shard, int& shards) {
  const size_t slash = text.find('/');
  try {
    if (slash == std::string::npos) throw std::invalid_argument("no /");
    size_t used = 0;
    shard = std::stoi(text.substr(0, slash), &used);
    if (used != slash) throw std::invalid_argument("trailing");
    const std::string n = text.substr(slash + 1);
    shards = std::stoi(n, &used);
    if (used != n.size()) throw std::invalid_argument("trailing");
  } catch (const std::exception&) {
    throw Error("--shard: expected K/N (e.g. 2/4), got '" + text + "'");
  }
  if (shards < 1 || shard < 1 || shard > shards) {
    throw Error("--shard: expected K/N with 1 <= K <= N, got '" + text + "'");
  }
}

std::string duration_text(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  const long long s = std::llround(seconds);
  char buffer[32];
  if (s >= 3600) std::snprintf(buffer, sizeof buffer, "%lldh%02lldm", s / 3600, s / 60 % 60);
  else if (s >= 60) std::snprintf(buffer, sizeof buffer, "%lldm%02llds", s / 60, s % 60);
  else std::snprintf(buffer, sizeof buffer, "%llds", s);
  return buffer;
}

// --slurm: write the array and merge scripts, and submit them unless --dry-run.
void submit_campaign(const Campaign& campaign, const CampaignOptions& o) {
  SlurmOptions slurm = o.slurm_options;
  slurm.cpus_per_task = o.workers > 0 ? o.workers : 1;
  slurm.keep_telemetry = o.keep;
  slurm.isolation = o.isolation;
  std::error_code error;
  slurm.cartpole_binary = std::filesystem::read_symlink("/proc/self/exe", error).string();
  const SlurmScripts scripts = write_slurm_scripts(campaign, o.out, slurm);
  std::printf("slurm      %s (array of %d shards)\n           %s (merge, after the array)\n",
              scripts.shard_script.c_str(), slurm.array, scripts.merge_script.c_str());
  if (o.dry_run) {
    std::printf("dry run    submit with: jobid=$(sbatch --parsable %s) && sbatch --dependency=afterok:\"${jobid%%%%;*}\" %s\n",
                shell_quoted(scripts.shard_script).c_str(), shell_quoted(scripts.merge_script).c_str());
    return;
  }
  const SlurmSubmission submission = submit_slurm_scripts(scripts);
  std::printf("submitted  array job %s, merge job %s; results in %s/campaign.sqlite when the merge ends\n",
              submission.array_job_id.c_str(), submission.merge_job_id.c_str(), o.out.c_str());
}

// A search axis's points, one line each, and the refusals (a bracket that does not bracket, a
// pre-scan that is not monotone): the messages of the error the command then ends with.
std::vector<std::string> print_search_results(const nlohmann::ordered_json& search, bool quiet) {
  std::vector<std::string> refusals;
  for (const auto& point : search["points"]) {
    std::string values;
    for (const auto& [key, value] : point["values"].items()) {
      values += (values.empty() ? "" : ", ") + key + " = " + value.get<std::string>();
    }
    const std::string where = "point " + std::to_string(point["point"].get<long long>()) +
                              (values.empty() ? "" : " (" + values + ")");
    const std::string outcome = point["outcome"].get<std::string>();
    const long long runs = point["runs_used"].get<long long>();
    if (outcome == "found") {
      if (!quiet) {
        std::printf("search     %s: %s boundary %s (%s .. %s, %s), %lld runs\n", where.c_str(),
                    search["key"].get<std::string>().c_str(), format_double(point["boundary"].get<double>()).c_str(),
                    format_double(point["lower"].get<double>()).c_str(),
                    format_double(point["upper"].get<double>()).c_str(),
                    point["direction"].get<std::string>().c_str(), runs);
      }
    } else if (outcome != "searching") {
      refusals.push_back(where + ": " + point["message"].get<std::string>());
      if (!quiet) std::printf("search     %s: refused: %s\n", where.c_str(), point["message"].get<std::string>().c_str());
    }
  }
  return refusals;
}

void execute_campaign(const CampaignOptions& o) {
  const Campaign campaign = load_campaign(o.file, o.overrides);
  require_not_a_run_directory("--out", o.out);  // also for --slurm, whose scripts go into DIR/slurm
  if (o.slurm) {
    submit_campaign(campaign, o);
    return;
  }
  CampaignRunOptions options;
  options.out = o.out;
  options.workers = o.workers;
  parse_shard(o.shard, options.shard, options.shards);
  options.keep = keep_telemetry_from_string(o.keep);
  options.interrupt = &interruption_flag();  // the runs in flight finish, then it stops
  if (!o.isolation.empty()) options.isolation = isolation_from_string(o.isolation);
  // This very executable (even if its file was replaced since): workers run the same build.
  options.worker_executable = "/proc/self/exe";
  const bool bar = !o.quiet && ::isatty(STDERR_FILENO) != 0;
  if (bar) {
    options.progress = [](const CampaignProgress& p) {
      const double rate = p.done > 0 ? 100.0 * static_cast<double>(p.passed) / static_cast<double>(p.done) : 0.0;
      const double eta = p.done > 0 ? p.elapsed / static_cast<double>(p.done) * static_cast<double>(p.total - p.done) : NAN;
      std::fprintf(stderr, "\r  campaign  %lld/%lld runs  pass %.1f%%  ETA %s   ", p.done, p.total, rate,
                   duration_text(eta).c_str());
    };
  }
  const CampaignRunReport report = run_campaign(campaign, options);
  if (bar) std::fprintf(stderr, "\n");
  const CampaignDatabase database = CampaignDatabase::open_existing(o.out);
  write_campaign_summary(database, o.out);
  if (!o.quiet) {
    const nlohmann::ordered_json summary = campaign_summary(database);
    const auto& base = summary["base"];
    std::printf("campaign   %s: %lld runs now, %lld already done (shard %s, %s workers)\n", campaign.name.c_str(),
                report.ran, report.skipped, o.shard.c_str(), to_string(report.isolation).c_str());
    if (report.crashed > 0) {
      std::printf("crashed    %lld runs now: their worker process died (status crashed, the signal in message)\n",
                  report.crashed);
    }
    std::printf("pass rate  %.4g (%lld of %lld finished; 95%% Wilson %.3g..%.3g)\n", base["pass_rate"].get<double>(),
                base["passed"].get<long long>(), base["runs"].get<long long>(),
                base["pass_rate_95_wilson"][0].get<double>(), base["pass_rate_95_wilson"][1].get<double>());
    std::printf("outputs    %s/{campaign.sqlite, summary.json}\n", o.out.c_str());
  }
  std::vector<std::string> refusals;
  if (const CampaignAxis* search = campaign.search_axis()) {
    refusals = print_search_results(campaign_summary(database)["search"], o.quiet);
    for (std::string& refusal : refusals) refusal = "search of '" + search->key + "', " + refusal;
  }
  if (!report.interrupted && options.shards == 1) report_after_campaign(o.out, o.quiet);  // DIR/report.html
  if (report.interrupted) {
    throw Interrupted(std::to_string(report.ran) + " runs done, recorded in " + o.out +
                      "/campaign.sqlite; rerun the same command to resume");
  }
  // Recorded (a resume does not run them again), and bad input all the same: exit 1.
  if (!refusals.empty()) throw Error(join(refusals, "; "));
}

}  // namespace

void add_campaign_command(CLI::App& app) {
  auto options = std::make_shared<CampaignOptions>();
  CLI::App* campaign = app.add_subcommand("campaign", "Run a validation campaign (parameter sweeps, Monte Carlo)");
  // The campaign file's path and --out reach the batch scripts of --slurm and printed commands.
  campaign->add_option("campaign", options->file, "Campaign file (YAML)")->check(one_line_path());
  campaign->add_option("--out,-o", options->out, "Output directory (created if missing; rerun to resume)")
      ->check(non_empty_path())
      ->check(one_line_path());
  campaign->add_option("--set", options->overrides,
                       "Override a key of the base scenario for every run, key.path=value (repeatable; part of the "
                       "campaign's identity: a resume takes the same --set)");
  campaign->add_option("--workers,-j", options->workers, "Workers (default: the machine's cores)")
      ->check(whole_number_in(1, 4096));
  campaign->add_option("--isolation", options->isolation,
                       "Workers as threads or processes (a crashing controller ends its run as crashed); default: "
                       "process when a controller is a plugin or python, else thread")
      ->check(one_of({"thread", "process"}));
  CLI::Option* shard = campaign->add_option("--shard", options->shard, "Run only shard K of N (K/N, 1-based)");
  campaign->add_option("--keep-telemetry", options->keep, "Run directories to keep: none, failures (default), all")
      ->check(one_of({"none", "failures", "all"}));
  campaign->add_flag("--quiet,-q", options->quiet, "No progress bar and no summary");
  CLI::Option* slurm =
      campaign->add_flag("--slurm", options->slurm, "Submit to Slurm: a job array of shards and a dependent merge job");
  CLI::Option* array =
      campaign->add_option("--array", options->slurm_options.array, "With --slurm: array tasks (shards), default 4")
          ->check(whole_number_in(1, 1000000));
  CLI::Option* partition =
      campaign->add_option("--partition", options->slurm_options.partition, "With --slurm: the partition")
      ->check([](const std::string& name) {
        return name.empty() ? std::string("expected a partition name, got an empty one (leave --partition out for "
                                          "the cluster's default)")
                            : std::string();
      });
  CLI::Option* time =
      campaign->add_option("--time", options->slurm_options.time_limit, "With --slurm: time limit per task (e.g. 1:00:00)")
          ->check(CLI::Validator(slurm_time_limit_problem, "TIME"));
  CLI::Option* dry_run =
      campaign->add_flag("--dry-run", options->dry_run, "With --slurm: write the batch scripts, do not submit");

  auto merge_out = std::make_shared<std::string>();
  auto merge_inputs = std::make_shared<std::vector<std::string>>();
  auto merge_list = std::make_shared<std::string>();
  CLI::App* merge = campaign->add_subcommand("merge", "Combine shard databases of one campaign into --out");
  merge->add_option("--out,-o", *merge_out, "Directory of the merged database")->required()
      ->check(non_empty_path())
      ->check(one_line_path());
  merge->add_option("shards", *merge_inputs, "Shard output directories")->check(one_line_path());
  merge->add_option("--shard-list", *merge_list,
                    "A file naming shard directories, one a line (for more than a command line holds)")
      ->check(non_empty_path());
  merge->callback([merge_out, merge_inputs, merge_list] {
    if (!merge_list->empty()) {
      const std::vector<std::string> listed = read_shard_list(*merge_list);
      merge_inputs->insert(merge_inputs->end(), listed.begin(), listed.end());
    }
    if (merge_inputs->empty()) {
      throw Error("campaign merge: expected shard directories (SHARD_DIR... or --shard-list FILE), got none");
    }
    const MergeOutcome merged = merge_campaign_shards(*merge_inputs, *merge_out);
    const CampaignDatabase target = CampaignDatabase::open_existing(*merge_out);
    write_campaign_summary(target, *merge_out);
    std::printf("merged     %zu databases into %s (%lld rows added to the first)\n", merge_inputs->size(),
                merged.path.c_str(), merged.added);
    report_after_campaign(*merge_out, false);  // DIR/report.html
    // A shard left out or unfinished: the merged results are partial, and say so (exit 3).
    if (merged.missing > 0) {
      std::fprintf(stderr,
                   "%s: incomplete: %lld of %lld rows (the first run missing is %lld%s): a shard is missing or "
                   "unfinished; run it (the same command resumes it) and merge again\n",
                   merged.path.c_str(), merged.expected - merged.missing, merged.expected, merged.first_missing.first,
                   merged.first_missing.second == "compare" ? ", compare" : "");
      throw CLI::RuntimeError(3);
    }
  });

  auto show_dir = std::make_shared<std::string>();
  auto show_run = std::make_shared<long long>(-1);
  auto show_compare = std::make_shared<bool>(false);
  CLI::App* show = campaign->add_subcommand("show", "Print a run's fully resolved scenario (cartpole run reproduces it)");
  show->add_option("directory", *show_dir, "Campaign output directory")->required();
  show->add_option("--run", *show_run, "Run index")->required();
  show->add_flag("--compare", *show_compare, "The compare configuration of that run");
  show->callback([show_dir, show_run, show_compare] {
    const CampaignDatabase database = CampaignDatabase::open_existing(*show_dir);
    const std::string file = database.meta("file");
    // The --set the campaign ran with, from its recorded text (verified by the digest below).
    const Campaign as_recorded = read_resolved_campaign(database.meta("resolved"), *show_dir + "/campaign.sqlite");
    const Campaign ran = load_campaign(file, as_recorded.base_overrides);
    if (ran.digest != database.meta("digest")) {
      const std::string recorded = database.meta("input_files");  // none from an earlier cartpole
      const std::string changed = ran.resolved_text != database.meta("resolved") ? "the campaign file " + file + " changed"
                                  : recorded.empty()                             ? std::string()
                                                                                 : changed_input_file(ran, recorded);
      throw Error(*show_dir + ": " + (changed.empty() ? "a file the runs read changed" : changed) +
                  " since the campaign ran; its runs cannot be reproduced from it");
    }
    // A search probe's value follows from its point's earlier outcomes: the row records it.
    std::string search_value;
    if (const CampaignAxis* search = ran.search_axis()) {
      for (const RunRecord& record : database.records()) {
        if (record.index != *show_run) continue;
        for (const auto& [key, value] : record.values) {
          if (key == search->key) search_value = value;
        }
      }
      if (search_value.empty() && *show_run >= 0 && *show_run < ran.runs()) {
        throw Error(*show_dir + ": run " + std::to_string(*show_run) + " is a probe of the search of '" + search->key +
                    "' that has not run (a probe's value follows from the earlier probes of its point, and a search "
                    "that concluded sooner never runs its later slots)");
      }
    }
    // resolved_scenario_of_run refuses --compare for a campaign without compare.
    std::cout << resolved_scenario_of_run(ran, *show_run, *show_compare, search_value);
  });

  campaign->callback([campaign, options, shard, slurm, array, partition, time, dry_run] {
    if (!campaign->get_subcommands().empty()) return;  // merge or show ran
    if (options->file.empty()) throw CLI::RequiredError("campaign FILE");
    if (options->out.empty()) throw CLI::RequiredError("--out");
    options->overrides = expand_override_files(options->overrides);
    const std::string slurm_only = "only --slurm submits jobs";
    require_given_with(array, slurm, "it sets the size of the Slurm job array; " + slurm_only);
    require_given_with(partition, slurm, "the Slurm partition of the jobs; " + slurm_only);
    require_given_with(time, slurm, "the Slurm time limit of each array task; " + slurm_only);
    require_given_with(dry_run, slurm, "it writes the Slurm batch scripts without submitting them");
    require_not_given_with(shard, slurm, "with --slurm the array tasks are the shards: --array N sets their number");
    // `--no-report` (registered by add_report_command) reaches the merge job's command line.
    options->slurm_options.no_report = campaign->get_option("--no-report")->count() > 0;
    execute_campaign(*options);
  });
}

}  // namespace cartpole
