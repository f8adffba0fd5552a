#include "src/io/atomic_file.h"

#include <signal.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "cartpole/core/error.h"

namespace cartpole {

std::string temporary_path(const std::string& path) {
  const std::filesystem::path target(path);
  std::string temporary_name = target.filename().string();
  temporary_name.insert(0, 1, '.');  // hidden, and never mistaken for the finished file
  temporary_name.append(".tmp.").append(std::to_string(::getpid()));
  return (target.parent_path() / temporary_name).string();
}

namespace {

// The writer's pid of a temporary name ".NAME.tmp.PID", optionally followed by a suffix SQLite
// adds to a database's name ("-journal", "-wal", "-shm"); 0 for any other name.
long temporary_writer(const std::string& name) {
  if (name.size() < 2 || name[0] != '.') return 0;
  std::string rest = name;
  for (const char* suffix : {"-journal", "-wal", "-shm"}) {
    const std::string s = suffix;
    if (rest.size() > s.size() && rest.compare(rest.size() - s.size(), s.size(), s) == 0) {
      rest.resize(rest.size() - s.size());
      break;
    }
  }
  const size_t at = rest.rfind(".tmp.");
  if (at == std::string::npos || at < 2) return 0;
  const std::string digits = rest.substr(at + 5);
  if (digits.empty() || digits.size() > 9) return 0;
  for (const char c : digits) {
    if (!std::isdigit(static_cast<unsigned char>(c))) return 0;
  }
  return std::stol(digits);
}

}  // namespace

int remove_stale_temporaries(const std::string& directory) {
  int removed = 0;
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(directory, error)) {
    if (!entry.is_regular_file(error)) continue;
    const long pid = temporary_writer(entry.path().filename().string());
    if (pid <= 0 || pid == static_cast<long>(::getpid())) continue;
    // Alive, or not ours to ask about (EPERM): it may still be writing.
    if (::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH) continue;
    if (std::filesystem::remove(entry.path(), error)) ++removed;
  }
  return removed;
}

AtomicFileWriter::AtomicFileWriter(std::string path) : path_(std::move(path)), temporary_(temporary_path(path_)) {
  file_ = std::fopen(temporary_.c_str(), "wb");
  if (file_ == nullptr) throw Error(path_ + ": cannot write output file: " + std::strerror(errno));
}

AtomicFileWriter::~AtomicFileWriter() {
  if (file_ != nullptr) {
    std::fclose(file_);
    std::remove(temporary_.c_str());
  }
}

void AtomicFileWriter::write(const std::string& piece) {
  if (file_ == nullptr) throw Error(path_ + ": write after commit");
  if (std::fwrite(piece.data(), 1, piece.size(), file_) != piece.size()) {
    throw Error(path_ + ": cannot write output file: " + std::strerror(errno));
  }
}

void AtomicFileWriter::commit() {
  std::FILE* file = file_;
  file_ = nullptr;
  if (std::fclose(file) != 0) {
    const std::string reason = std::strerror(errno);
    std::remove(temporary_.c_str());
    throw Error(path_ + ": cannot write output file: " + reason);
  }
  if (std::rename(temporary_.c_str(), path_.c_str()) != 0) {
    const std::string reason = std::strerror(errno);
    std::remove(temporary_.c_str());
    throw Error(path_ + ": cannot move the finished file into place: " + reason);
  }
}

void write_file_atomically(const std::string& path, const std::string& contents) {
  AtomicFileWriter file(path);
  file.write(contents);
  file.commit();
}

}  // namespace cartpole
