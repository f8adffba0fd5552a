#include "src/campaign/slurm_submission.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <regex>

#include "cartpole/core/error.h"
#include "src/core/shell_words.h"
#include "src/io/atomic_file.h"
#include "src/io/child_process.h"

namespace cartpole {
namespace fs = std::filesystem;
namespace {

bool is_slurm_word(const std::string& text, const std::string& also) {
  return !text.empty() && std::all_of(text.begin(), text.end(), [&](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) != 0 || also.find(c) != std::string::npos;
  });
}

// A path as the value of `#SBATCH --output=`: a filename pattern (man sbatch, "filename pattern":
// %% is a literal %; a backslash anywhere turns every pattern off, so none can be expressed), then
// a directive value (sbatch splits a #SBATCH line at blanks and at an unquoted #, and reads
// "..." with \" inside as one word).
std::string sbatch_output_value(const fs::path& directory, const std::string& file_pattern) {
  std::string value = "\"";
  for (const char c : directory.string() + "/") {
    if (c == '%') value += "%%";
    else if (c == '"') value += "\\\"";
    else value += c;
  }
  return value + file_pattern + "\"";
}

// What sbatch's --output cannot carry, refused naming --out as the user gave it.
void require_expressible_in_sbatch_output(const std::string& out, const fs::path& directory) {
  if (directory.string().find('\\') != std::string::npos) {
    throw Error("--out " + shell_quoted(out) + ": a backslash cannot be written in sbatch's --output (it turns off "
                "the %a that names each shard's log): choose a directory without one");
  }
}

void require_one_line(const std::string& what, const std::string& text) {
  if (const std::string problem = control_character_problem(text); !problem.empty()) {
    throw Error(what + " " + problem + ": a batch script cannot carry it");
  }
}

std::string sbatch_failure(const std::vector<std::string>& argv, const ChildProcessResult& r) {
  std::string why;
  if (!r.started) why = "cannot run sbatch: " + r.err + " (is Slurm's sbatch on PATH?)";
  else if (r.signal != 0) why = "sbatch was ended by signal " + std::to_string(r.signal);
  else why = "sbatch failed (exit " + std::to_string(r.exit_code) + ")";
  std::string err = r.started ? r.err : "";
  while (!err.empty() && std::isspace(static_cast<unsigned char>(err.back())) != 0) err.pop_back();
  return why + (err.empty() ? "" : ": " + err) + " [command: " + shell_command(argv) + "]";
}

// `sbatch --parsable ...`: its stdout is "jobid" or "jobid;cluster"; anything else (a wrapper's
// chatter, an empty line) is not a job id and is refused rather than passed on to --dependency.
std::string submit(const std::vector<std::string>& arguments) {
  std::vector<std::string> argv = {"sbatch", "--parsable"};
  argv.insert(argv.end(), arguments.begin(), arguments.end());
  const ChildProcessResult r = run_child_process(argv);
  if (!r.started || r.signal != 0 || r.exit_code != 0) throw Error(sbatch_failure(argv, r));
  std::string out = r.out;
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  static const std::regex job_id(R"(([0-9]+)(;[A-Za-z0-9_.-]+)?)");
  std::smatch match;
  if (!std::regex_match(out, match, job_id)) {
    throw Error("sbatch printed " + shell_quoted(out) + " on stdout, not a job id (digits, optionally ;cluster) [command: " +
                shell_command(argv) + "]");
  }
  return match[1].str();
}

}  // namespace

std::string slurm_time_limit_problem(const std::string& time) {
  const std::string expected =
      "expected a Slurm time limit: minutes, MM:SS, HH:MM:SS, D-HH, D-HH:MM or D-HH:MM:SS (minutes and seconds "
      "below 60 and hours below 24 after another field), or UNLIMITED, got '" + time + "'";
  static const std::regex form(R"((?:([0-9]{1,9})-)?([0-9]{1,9})(?::([0-9]{1,2}))?(?::([0-9]{1,2}))?)");
  if (time == "UNLIMITED" || time == "unlimited" || time == "INFINITE" || time == "infinite") return "";
  std::smatch m;
  if (!std::regex_match(time, m, form)) return expected;
  const bool days = m[1].matched;
  // Without days the fields are M, M:S or H:M:S; with days H, H:M or H:M:S.
  const int fields = 1 + (m[3].matched ? 1 : 0) + (m[4].matched ? 1 : 0);
  const char* names[3] = {nullptr, nullptr, nullptr};
  if (days) names[0] = "hours", names[1] = "minutes", names[2] = "seconds";
  else if (fields == 2) names[0] = "minutes", names[1] = "seconds";
  else names[0] = "hours", names[1] = "minutes", names[2] = "seconds";
  for (int i = 0; i < fields; ++i) {
    const bool follows_another = days || i > 0;
    if (!follows_another) continue;
    const long value = std::stol(m[2 + i].str());
    const long limit = std::string(names[i]) == "hours" ? 24 : 60;
    if (value >= limit) return expected + " (" + names[i] + " " + m[2 + i].str() + " is not below " + std::to_string(limit) + ")";
  }
  return "";
}

SlurmScripts write_slurm_scripts(const Campaign& campaign, const std::string& out, const SlurmOptions& o) {
  if (o.array < 1 || o.array > 1'000'000) {
    throw Error("--array: expected 1 to 1000000 array tasks, got " + std::to_string(o.array));
  }
  if (o.cpus_per_task < 1) throw Error("--workers: expected at least 1 per array task");
  // A partition list is names and commas; nothing else is a partition.
  if (!o.partition.empty() && !is_slurm_word(o.partition, "_-.,")) {
    throw Error("--partition: expected a partition name (letters, digits, _ - . and , between names), got " +
                shell_quoted(o.partition));
  }
  if (!o.time_limit.empty()) {
    if (const std::string problem = slurm_time_limit_problem(o.time_limit); !problem.empty()) {
      throw Error("--time: " + problem);
    }
  }
  if (o.cartpole_binary.empty()) throw Error("the cartpole executable's path is unknown");
  require_one_line("--out: the output directory's path", out);
  require_one_line("the campaign file's path", campaign.file);
  require_one_line("the campaign's name", campaign.name);
  require_one_line("the cartpole executable's path", o.cartpole_binary);
  const fs::path dir = fs::absolute(out).lexically_normal();
  const fs::path slurm = dir / "slurm";
  require_expressible_in_sbatch_output(out, slurm);
  const std::string shard_log = sbatch_output_value(slurm, "shard_%a.log");
  const std::string merge_log = sbatch_output_value(slurm, "merge.log");
  std::error_code error;
  fs::create_directories(slurm, error);
  if (error) throw Error(slurm.string() + ": cannot create: " + error.message());
  const std::string campaign_file = fs::absolute(campaign.file).lexically_normal().string();
  const std::string n = std::to_string(o.array);
  std::string header = "#!/bin/bash\n";
  if (!o.partition.empty()) header += "#SBATCH --partition=" + o.partition + "\n";
  if (!o.time_limit.empty()) header += "#SBATCH --time=" + o.time_limit + "\n";
  const bool plain_name = is_slurm_word(campaign.name, "_-.");

  SlurmScripts scripts;
  scripts.shard_script = (slurm / "shards.sbatch").string();
  scripts.merge_script = (slurm / "merge.sbatch").string();
  scripts.shard_list = (slurm / "shards.txt").string();
  // The shard's command up to its directory; the base overrides are the user's text: quoted.
  std::vector<std::string> shard_command = {o.cartpole_binary, "campaign", campaign_file};
  for (const std::string& assignment : campaign.base_overrides) {
    shard_command.push_back("--set");
    shard_command.push_back(assignment);
  }
  shard_command.push_back("--out");
  // The array task's shard directory: the quoted prefix, then the task id bash expands.
  const std::string shard_out = shell_quoted((dir / "shards").string() + "/") + "\"$SLURM_ARRAY_TASK_ID\"";
  std::vector<std::string> shard_options = {"--workers", std::to_string(o.cpus_per_task), "--keep-telemetry",
                                            o.keep_telemetry};
  if (!o.isolation.empty()) shard_options.insert(shard_options.end(), {"--isolation", o.isolation});
  shard_options.emplace_back("--quiet");
  write_file_atomically(
      scripts.shard_script,
      header + "#SBATCH --job-name=cartpole-" + (plain_name ? campaign.name : "campaign") + "\n#SBATCH --array=1-" + n +
          "\n#SBATCH --cpus-per-task=" + std::to_string(o.cpus_per_task) + "\n#SBATCH --output=" + shard_log +
          "\n# One shard of the campaign " + shell_quoted(campaign.name) +
          " per array task, each in its own database.\n"
          "set -euo pipefail\n"
          "exec " + shell_command(shard_command) + " " + shard_out +
          " --shard \"$SLURM_ARRAY_TASK_ID\"/" + n + " " +
          shell_command(shard_options) + "\n");
  // The merge reads the shard directories from a file: N paths as arguments would pass ARG_MAX
  // for a large array.
  std::string shard_list;
  for (int k = 1; k <= o.array; ++k) shard_list += (dir / "shards" / std::to_string(k)).string() + "\n";
  write_file_atomically(scripts.shard_list, shard_list);
  write_file_atomically(scripts.merge_script,
                        header + "#SBATCH --job-name=cartpole-merge\n#SBATCH --output=" + merge_log +
                            "\n# Submitted with --dependency=afterok:<the shards' array job>.\n"
                            "set -euo pipefail\n"
                            "exec " +
                            shell_command({o.cartpole_binary, "campaign", "merge", "--out", dir.string(), "--shard-list",
                                           scripts.shard_list}) +
                            (o.no_report ? " --no-report" : "") + "\n");
  return scripts;
}

SlurmSubmission submit_slurm_scripts(const SlurmScripts& scripts) {
  SlurmSubmission submission;
  submission.array_job_id = submit({scripts.shard_script});
  try {
    submission.merge_job_id = submit({"--dependency=afterok:" + submission.array_job_id, scripts.merge_script});
  } catch (const Error& e) {
    throw Error(std::string(e.what()) + "; the shards' array job " + submission.array_job_id +
                " was submitted: cancel it (scancel " + submission.array_job_id +
                ") or submit the merge by hand when it ends");
  }
  return submission;
}

}  // namespace cartpole
