// Output files are written atomically: to a temporary name in the same directory, then renamed
// over the target, so a reader (or a crash) never sees a half-written file.
#pragma once

#include <string>

namespace cartpole {

// Writes `contents` to `path` atomically. Throws cartpole::Error naming the path and the reason.
void write_file_atomically(const std::string& path, const std::string& contents);

}  // namespace cartpole
