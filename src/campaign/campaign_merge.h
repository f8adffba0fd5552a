// `cartpole campaign merge --out DIR SHARD_DIR...`: the rows of shard databases of one campaign in
// DIR/campaign.sqlite (added to what DIR holds already). The merged database is made in a
// temporary file beside the target and moved into place only when every shard merged: a merge
// that fails leaves DIR as it was. --out naming one of the shards (under any spelling) is refused.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace cartpole {

struct MergeOutcome {
  std::string path;        // DIR/campaign.sqlite
  long long added = 0;     // rows added to the first database
  long long expected = 0;  // rows the plan has: runs × configurations (a search axis: the probes each
                           // concluded point took, and for each other point its probes so far + 1)
  long long missing = 0;   // of those, not in the merged database (a search: the points not concluded)
  std::pair<long long, std::string> first_missing{-1, ""};  // (run index, configuration)
};

// Throws cartpole::Error for a shard that is not a database of the same campaign (or fails its
// checks), differing rows, --out naming a shard, or a directory holding a `cartpole run`.
MergeOutcome merge_campaign_shards(const std::vector<std::string>& shard_directories, const std::string& out_directory);

// True when `a` and `b` name the same directory or file: the same inode when both exist (hard
// links, bind mounts), else the same path after resolving symbolic links and "..".
bool same_file_system_entry(const std::string& a, const std::string& b);

// Throws cartpole::Error when `directory` holds the outputs of a `cartpole run` (run.json,
// telemetry.csv, ...): a campaign's files and a run's would mix there. `option` names the option.
void require_not_a_run_directory(const std::string& option, const std::string& directory);

}  // namespace cartpole
