#include "src/io/file_digest.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "cartpole/core/error.h"

namespace cartpole {
namespace {

namespace fs = std::filesystem;

fs::path write_temporary(const std::string& name, const std::string& bytes) {
  const fs::path path = fs::path(::testing::TempDir()) / ("file_digest_" + name);
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

// FIPS 180-2 test vectors.
TEST(Sha256, MatchesTheStandardTestVectors) {
  EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
}

TEST(Sha256, OfAFileSpanningManyReadBlocks) {
  // One million 'a': the FIPS 180-2 long vector, larger than one read block.
  const fs::path path = write_temporary("million_a", std::string(1000000, 'a'));
  EXPECT_EQ(sha256_hex_of_file(path.string()), "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST(ReadFileBytes, KeepsEveryByteIncludingNulAndCarriageReturn) {
  std::string bytes("<robot>\r\n\0\x01\xff</robot>", 20);
  bytes += std::string(70000, '\0');  // and past a read block
  const fs::path path = write_temporary("binary", bytes);
  EXPECT_EQ(read_file_bytes(path.string()), bytes);
  EXPECT_EQ(sha256_hex_of_file(path.string()), sha256_hex(bytes));
}

TEST(Sha256, UnreadableFileIsAnErrorNamingIt) {
  const std::string missing = (fs::path(::testing::TempDir()) / "file_digest_no_such_file.urdf").string();
  try {
    sha256_hex_of_file(missing);
    FAIL() << "expected an Error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), missing + ": cannot read file: No such file or directory");
  }
  EXPECT_THROW(read_file_bytes(missing), Error);
}

}  // namespace
}  // namespace cartpole
