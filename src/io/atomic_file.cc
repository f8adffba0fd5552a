#include "cartpole/io/atomic_file.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "cartpole/core/error.h"

namespace cartpole {

namespace {

std::string temporary_path(const std::string& path) {
  const std::filesystem::path target(path);
  std::string temporary_name = target.filename().string();
  temporary_name.insert(0, 1, '.');  // hidden, and never mistaken for the finished file
  temporary_name.append(".tmp.").append(std::to_string(::getpid()));
  return (target.parent_path() / temporary_name).string();
}

}  // namespace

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
