#include "cartpole/io/atomic_file.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "cartpole/core/error.h"

namespace cartpole {

void write_file_atomically(const std::string& path, const std::string& contents) {
  const std::filesystem::path target(path);
  std::string temporary_name = target.filename().string();
  temporary_name.insert(0, 1, '.');  // hidden, and never mistaken for the finished file
  temporary_name.append(".tmp.").append(std::to_string(::getpid()));
  const std::filesystem::path temporary = target.parent_path() / temporary_name;
  std::FILE* file = std::fopen(temporary.c_str(), "wb");
  if (file == nullptr) {
    throw Error(path + ": cannot write output file: " + std::strerror(errno));
  }
  const bool written = std::fwrite(contents.data(), 1, contents.size(), file) == contents.size();
  const bool closed = std::fclose(file) == 0;
  if (!written || !closed) {
    const std::string reason = std::strerror(errno);
    std::remove(temporary.c_str());
    throw Error(path + ": cannot write output file: " + reason);
  }
  if (std::rename(temporary.c_str(), target.c_str()) != 0) {
    const std::string reason = std::strerror(errno);
    std::remove(temporary.c_str());
    throw Error(path + ": cannot move the finished file into place: " + reason);
  }
}

}  // namespace cartpole
