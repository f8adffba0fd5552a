// An exclusive lock on an output directory, so two cartpole processes never write one run or
// campaign directory at the same time (they would interleave files or run the same runs twice).
// flock(2) on DIR/.cartpole.lock: the kernel drops it when the process ends, however it ends, so a
// killed process never leaves a stale lock behind. The file holds the holder's pid, for messages.
#pragma once

#include <string>

namespace cartpole {

class DirectoryLock {
 public:
  // Creates `directory` if needed and locks it. Throws cartpole::Error "DIR: another cartpole
  // process (pid N) is writing this directory (<what>)" when it is held.
  DirectoryLock(const std::string& directory, const std::string& what);
  ~DirectoryLock();
  DirectoryLock(const DirectoryLock&) = delete;
  DirectoryLock& operator=(const DirectoryLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace cartpole
