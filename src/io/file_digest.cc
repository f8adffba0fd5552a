#include "src/io/file_digest.h"

#include <openssl/err.h>
#include <openssl/evp.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <utility>

#include "cartpole/core/error.h"

namespace cartpole {
namespace {

struct FileCloser {
  void operator()(std::FILE* file) const { std::fclose(file); }
};
using File = std::unique_ptr<std::FILE, FileCloser>;

struct DigestContextFree {
  void operator()(EVP_MD_CTX* context) const { EVP_MD_CTX_free(context); }
};

File open_for_reading(const std::string& path) {
  File file(std::fopen(path.c_str(), "rb"));
  if (!file) throw Error(path + ": cannot read file: " + std::strerror(errno));
  return file;
}

// Calls `consume(data, size)` for each block of the file, in order.
template <typename Consume>
void read_blocks(const std::string& path, Consume consume) {
  const File file = open_for_reading(path);
  char block[1 << 16];
  size_t got = 0;
  while ((got = std::fread(block, 1, sizeof block, file.get())) > 0) consume(block, got);
  if (std::ferror(file.get()) != 0) throw Error(path + ": cannot read file: " + std::strerror(errno));
}

// An OpenSSL failure is not the user's input, but it is reported the same way: what was being
// digested and OpenSSL's own reason.
[[noreturn]] void throw_openssl_error(const std::string& what) {
  char reason[256] = "unknown OpenSSL error";
  if (const unsigned long code = ERR_get_error(); code != 0) ERR_error_string_n(code, reason, sizeof reason);
  throw Error(what + ": cannot compute its SHA-256: " + reason);
}

class Sha256 {
 public:
  explicit Sha256(std::string what) : what_(std::move(what)), context_(EVP_MD_CTX_new()) {
    if (!context_ || EVP_DigestInit_ex(context_.get(), EVP_sha256(), nullptr) != 1) throw_openssl_error(what_);
  }
  void add(const void* data, size_t size) {
    if (EVP_DigestUpdate(context_.get(), data, size) != 1) throw_openssl_error(what_);
  }
  std::string hex() {
    unsigned char digest[EVP_MAX_MD_SIZE];
    unsigned int size = 0;
    if (EVP_DigestFinal_ex(context_.get(), digest, &size) != 1) throw_openssl_error(what_);
    static constexpr char kDigits[] = "0123456789abcdef";
    std::string text;
    text.reserve(2 * size);
    for (unsigned int i = 0; i < size; ++i) {
      text.push_back(kDigits[digest[i] >> 4]);
      text.push_back(kDigits[digest[i] & 0x0f]);
    }
    return text;
  }

 private:
  std::string what_;
  std::unique_ptr<EVP_MD_CTX, DigestContextFree> context_;
};

}  // namespace

std::string sha256_hex(std::string_view bytes) {
  Sha256 sha("a byte string");
  sha.add(bytes.data(), bytes.size());
  return sha.hex();
}

std::string sha256_hex_of_file(const std::string& path) {
  Sha256 sha(path);
  read_blocks(path, [&sha](const char* data, size_t size) { sha.add(data, size); });
  return sha.hex();
}

std::string read_file_bytes(const std::string& path) {
  std::string bytes;
  read_blocks(path, [&bytes](const char* data, size_t size) { bytes.append(data, size); });
  return bytes;
}

}  // namespace cartpole
