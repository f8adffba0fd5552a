// File helpers shared by tests that build run directories and model files by hand.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace cartpole::testing {

// An empty directory `name` under the test's temporary directory (emptied if it exists).
inline std::filesystem::path fresh_directory(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline void write_file(const std::filesystem::path& path, const std::string& bytes) {
  std::filesystem::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << bytes;
}

// Every path under `root` with its size, sorted ("" entries when `root` is not a directory): what a
// refused command must leave as it was.
inline std::vector<std::string> directory_listing(const std::filesystem::path& root) {
  std::vector<std::string> entries;
  if (!std::filesystem::is_directory(root)) return entries;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(root)) {
    entries.push_back(entry.path().string() + (entry.is_regular_file() ? " " + std::to_string(entry.file_size()) : "/"));
  }
  std::sort(entries.begin(), entries.end());
  return entries;
}

inline std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace cartpole::testing
