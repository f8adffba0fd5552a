// SHA-256 digests of files, as run.json records them for the files a run directory carries
// (src/io/run_model_files.h): 64 lowercase hex digits, the form `sha256sum` prints.
#pragma once

#include <string>
#include <string_view>

namespace cartpole {

// SHA-256 of `bytes`.
std::string sha256_hex(std::string_view bytes);

// SHA-256 of the file's contents. Throws cartpole::Error naming the path when it cannot be read.
std::string sha256_hex_of_file(const std::string& path);

// The whole file, bytes unchanged. Throws cartpole::Error naming the path when it cannot be read.
std::string read_file_bytes(const std::string& path);

}  // namespace cartpole
