// Output files are written atomically: to a temporary name in the same directory, then renamed
// over the target, so a reader (or a crash) never sees a half-written file.
#pragma once

#include <cstdio>
#include <string>

namespace cartpole {

// The temporary a writer of `path` in this process uses: ".NAME.tmp.PID" beside it.
std::string temporary_path(const std::string& path);

// Removes the temporaries in `directory` (named as temporary_path() names them, also with the
// suffixes SQLite adds: -journal, -wal, -shm) whose writing process is no longer alive: what a
// killed process leaves behind. Returns how many were removed. Call it only while holding the
// directory's lock (another host's process cannot be asked whether it is alive).
int remove_stale_temporaries(const std::string& directory);

// Writes `contents` to `path` atomically. Throws cartpole::Error naming the path and the reason.
void write_file_atomically(const std::string& path, const std::string& contents);

// The same for a file written piece by piece (a streamed telemetry.csv): the pieces go to the
// temporary file, commit() moves it over `path`; destroyed without commit(), it removes the
// temporary, so an error or an exception never leaves a partial file behind.
class AtomicFileWriter {
 public:
  explicit AtomicFileWriter(std::string path);  // throws cartpole::Error if it cannot be created
  ~AtomicFileWriter();
  AtomicFileWriter(const AtomicFileWriter&) = delete;
  AtomicFileWriter& operator=(const AtomicFileWriter&) = delete;

  void write(const std::string& piece);  // throws cartpole::Error (disk full, ...)
  void commit();

 private:
  std::string path_, temporary_;
  std::FILE* file_ = nullptr;
};

}  // namespace cartpole
