#include "src/core/input_file.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "cartpole/core/error.h"
#include "src/core/utf8.h"

namespace cartpole {

void require_regular_file(const std::string& path, const std::string& what) {
  namespace fs = std::filesystem;
  std::error_code error;
  const fs::file_status status = fs::status(path, error);
  const std::string cannot = path + ": cannot open " + what + ": ";
  if (!fs::exists(status)) throw Error(cannot + "no such file");
  if (fs::is_directory(status)) throw Error(cannot + "it is a directory");
  if (!fs::is_regular_file(status)) throw Error(cannot + "not a regular file (a device, FIFO or socket)");
}

std::string read_input_file(const std::string& path, const std::string& what) {
  require_regular_file(path, what);
  std::error_code error;
  const std::uintmax_t size = std::filesystem::file_size(path, error);
  if (!error && size > kMaxInputFileBytes) {
    throw Error(path + ": cannot open " + what + ": " + std::to_string(size) + " bytes, more than the " +
                std::to_string(kMaxInputFileBytes >> 20) + " MiB an input file may have");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot open " + what + ": not readable");
  std::ostringstream text;
  text << in.rdbuf();
  std::string contents = text.str();
  if (const std::optional<std::size_t> bad = first_invalid_utf8(contents)) {
    throw Error(path + ": " + what + " is not UTF-8 text: " + describe_text_position(contents, *bad));
  }
  return contents;
}

}  // namespace cartpole
