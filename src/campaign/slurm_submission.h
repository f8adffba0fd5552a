// A campaign on a Slurm cluster: a job array with one shard per array task (each shard its own
// database in DIR/shards/K, so no two processes write one SQLite file over a shared file system)
// and a merge job that depends on the whole array (afterok) and writes DIR/campaign.sqlite and
// the summary. The scripts are plain sbatch files in DIR/slurm/, readable and resubmittable by
// hand; resubmitting resumes every shard where it stopped.
//
// Nothing the user wrote reaches them unquoted: paths and names with control characters are
// refused; in the scripts' commands every word is shell-quoted; in `#SBATCH --output=` the
// directory is escaped as sbatch reads a directive (a double-quoted value) and a filename pattern
// (a literal % is %%), and what neither can express (a backslash) is refused. sbatch is run with
// an argument vector, never a shell.
#pragma once

#include <string>

#include "cartpole/campaign/campaign_file.h"
#include "cartpole/campaign/campaign_runner.h"

namespace cartpole {

struct SlurmOptions {
  int array = 4;                 // array tasks = shards
  std::string partition;         // empty: the cluster's default
  std::string time_limit;        // per task, Slurm's format ("1:00:00"); empty: the partition's
  int cpus_per_task = 1;         // each shard runs this many workers
  std::string keep_telemetry = "failures";
  std::string isolation;         // each shard's --isolation (thread, process); empty: its default
  std::string cartpole_binary;   // absolute path of the cartpole executable the jobs run
  bool no_report = false;        // the merge job writes no DIR/report.html (campaign --no-report)
};

struct SlurmScripts {
  std::string shard_script;  // DIR/slurm/shards.sbatch
  std::string merge_script;  // DIR/slurm/merge.sbatch
  std::string shard_list;    // DIR/slurm/shards.txt: the shard directories, one a line (merge --shard-list)
};

// Writes the two scripts and the shard list (atomically). Throws cartpole::Error for bad options
// and for an output directory, campaign or executable path the scripts cannot carry.
SlurmScripts write_slurm_scripts(const Campaign& campaign, const std::string& out, const SlurmOptions& options);

struct SlurmSubmission {
  std::string array_job_id;
  std::string merge_job_id;
};

// Submits the array, then the merge job with --dependency=afterok:<array>, each as
// `sbatch --parsable SCRIPT` with an argument vector; the job id is sbatch's stdout, which must be
// digits (optionally ";cluster"). Throws cartpole::Error with sbatch's stderr when it fails (no
// sbatch, no controller, a bad partition).
SlurmSubmission submit_slurm_scripts(const SlurmScripts& scripts);

// "" for a time limit sbatch accepts (minutes, MM:SS, HH:MM:SS, D-HH, D-HH:MM, D-HH:MM:SS, with
// minutes and seconds below 60 and hours below 24 where they follow another field; or UNLIMITED),
// else what is wrong with it, for "--time: expected ..., got '...'".
std::string slurm_time_limit_problem(const std::string& time);

}  // namespace cartpole
