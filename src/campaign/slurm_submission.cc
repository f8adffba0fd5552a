#include "cartpole/campaign/slurm_submission.h"

#include <sys/wait.h>

#include <array>
#include <cctype>
#include <cstdio>
#include <filesystem>

#include "cartpole/core/error.h"
#include "cartpole/io/atomic_file.h"

namespace cartpole {
namespace fs = std::filesystem;
namespace {

// Single-quoted for the shell: every ' becomes '\''.
std::string shell_quoted(const std::string& text) {
  std::string q = "'";
  for (const char c : text) {
    if (c == '\'') q += "'\\''";
    else q += c;
  }
  return q + "'";
}

bool is_slurm_safe(const std::string& text) {
  for (const char c : text) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == ':' || c == '.')) return false;
  }
  return true;
}

std::string run_sbatch(const std::string& arguments) {
  const std::string command = "sbatch --parsable " + arguments + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) throw Error("cannot run sbatch: " + command);
  std::string output;
  std::array<char, 512> buffer{};
  size_t n = 0;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) output.append(buffer.data(), n);
  const int status = pclose(pipe);
  while (!output.empty() && (output.back() == '\n' || output.back() == '\r')) output.pop_back();
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    throw Error("sbatch failed (" + (WIFEXITED(status) ? "exit " + std::to_string(WEXITSTATUS(status)) : "killed") +
                "): " + (output.empty() ? "no output" : output) + " [command: " + command + "]");
  }
  // --parsable prints "jobid" or "jobid;cluster".
  return output.substr(0, output.find(';'));
}

}  // namespace

SlurmScripts write_slurm_scripts(const Campaign& campaign, const std::string& out, const SlurmOptions& o) {
  if (o.array < 1 || o.array > 1'000'000) throw Error("--array: expected 1 to 1000000 tasks, got " + std::to_string(o.array));
  if (o.cpus_per_task < 1) throw Error("--workers: expected at least 1 per array task");
  if (!o.partition.empty() && !is_slurm_safe(o.partition)) throw Error("--partition: not a partition name: '" + o.partition + "'");
  if (!o.time_limit.empty() && !is_slurm_safe(o.time_limit)) throw Error("--time: not a Slurm time: '" + o.time_limit + "'");
  if (o.cartpole_binary.empty()) throw Error("the cartpole executable's path is unknown");
  const fs::path dir = fs::absolute(out).lexically_normal();
  const fs::path slurm = dir / "slurm";
  std::error_code error;
  fs::create_directories(slurm, error);
  if (error) throw Error(slurm.string() + ": cannot create: " + error.message());
  const std::string campaign_file = fs::absolute(campaign.file).lexically_normal().string();
  const std::string n = std::to_string(o.array);
  std::string header = "#!/bin/bash\n";
  if (!o.partition.empty()) header += "#SBATCH --partition=" + o.partition + "\n";
  if (!o.time_limit.empty()) header += "#SBATCH --time=" + o.time_limit + "\n";

  SlurmScripts scripts;
  scripts.shard_script = (slurm / "shards.sbatch").string();
  scripts.merge_script = (slurm / "merge.sbatch").string();
  write_file_atomically(
      scripts.shard_script,
      header + "#SBATCH --job-name=cartpole-" + (is_slurm_safe(campaign.name) ? campaign.name : "campaign") +
          "\n#SBATCH --array=1-" + n + "\n#SBATCH --cpus-per-task=" + std::to_string(o.cpus_per_task) +
          "\n#SBATCH --output=" + (slurm / "shard_%a.log").string() +
          "\n# One shard of campaign '" + campaign.name + "' per array task, each in its own database.\n"
          "set -euo pipefail\n"
          "exec " + shell_quoted(o.cartpole_binary) + " campaign " + shell_quoted(campaign_file) +
          " --out " + shell_quoted((dir / "shards").string()) + "/\"$SLURM_ARRAY_TASK_ID\"" +
          " --shard \"$SLURM_ARRAY_TASK_ID\"/" + n + " --workers " + std::to_string(o.cpus_per_task) +
          " --keep-telemetry " + o.keep_telemetry + " --quiet\n");
  std::string shard_dirs;
  for (int k = 1; k <= o.array; ++k) {
    shard_dirs.append(" ").append(shell_quoted((dir / "shards" / std::to_string(k)).string()));
  }
  write_file_atomically(scripts.merge_script,
                        header + "#SBATCH --job-name=cartpole-merge\n#SBATCH --output=" + (slurm / "merge.log").string() +
                            "\n# Submitted with --dependency=afterok:<the shards' array job>.\n"
                            "set -euo pipefail\n"
                            "exec " + shell_quoted(o.cartpole_binary) + " campaign merge --out " +
                            shell_quoted(dir.string()) + shard_dirs + "\n");
  return scripts;
}

SlurmSubmission submit_slurm_scripts(const SlurmScripts& scripts) {
  SlurmSubmission submission;
  submission.array_job_id = run_sbatch(shell_quoted(scripts.shard_script));
  submission.merge_job_id =
      run_sbatch("--dependency=afterok:" + submission.array_job_id + " " + shell_quoted(scripts.merge_script));
  return submission;
}

}  // namespace cartpole
