// A campaign on a Slurm cluster: a job array with one shard per array task (each shard its own
// database in DIR/shards/K, so no two processes write one SQLite file over a shared file system)
// and a merge job that depends on the whole array (afterok) and writes DIR/campaign.sqlite and
// the summary. The scripts are plain sbatch files in DIR/slurm/, readable and resubmittable by
// hand; resubmitting resumes every shard where it stopped.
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
  std::string cartpole_binary;   // absolute path of the cartpole executable the jobs run
};

struct SlurmScripts {
  std::string shard_script;  // DIR/slurm/shards.sbatch
  std::string merge_script;  // DIR/slurm/merge.sbatch
};

// Writes the two scripts (atomically). Throws cartpole::Error for bad options.
SlurmScripts write_slurm_scripts(const Campaign& campaign, const std::string& out, const SlurmOptions& options);

struct SlurmSubmission {
  std::string array_job_id;
  std::string merge_job_id;
};

// Submits the array, then the merge job with --dependency=afterok:<array>. Throws cartpole::Error
// with sbatch's own message when it fails (no sbatch, no controller, a bad partition).
SlurmSubmission submit_slurm_scripts(const SlurmScripts& scripts);

}  // namespace cartpole
