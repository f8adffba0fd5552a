// `campaign merge --shard-list FILE`: the shard directories to merge, one a line, for more shards
// than a command line holds (ARG_MAX): the merge job of `campaign --slurm` names DIR/slurm/shards.txt.
#pragma once

#include <string>
#include <vector>

namespace cartpole {

// Each non-empty line is a directory (relative paths are relative to the current directory, as
// on the command line); a line's leading and trailing blanks are part of its path. Throws
// cartpole::Error "FILE:LINE: ..." for a line with a control character, and "FILE: ..." for a
// list that names no directory.
std::vector<std::string> read_shard_list(const std::string& file);

}  // namespace cartpole
