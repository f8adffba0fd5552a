#include "src/io/directory_lock.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <optional>

#include "cartpole/core/error.h"
#include "tests/support/temp_files.h"

namespace cartpole {
namespace {

TEST(DirectoryLock, ASecondWriterIsRefusedUntilTheFirstIsDone) {
  const std::string dir = (cartpole::testing::fresh_directory("locked") / "out").string();
  std::optional<DirectoryLock> first;
  first.emplace(dir, "first");
  try {
    DirectoryLock second(dir, "cartpole run x.yaml");
    ADD_FAILURE() << "locked twice";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr(dir + ": another cartpole process (pid " + std::to_string(::getpid()) +
                                               ") is writing this directory (cartpole run x.yaml)"));
  }
  first.reset();
  EXPECT_NO_THROW(DirectoryLock(dir, "again"));
}

}  // namespace
}  // namespace cartpole
