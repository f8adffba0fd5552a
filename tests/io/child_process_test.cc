#include "src/io/child_process.h"

#include <gtest/gtest.h>

#include <string>

namespace cartpole {
namespace {

TEST(ChildProcess, KeepsStdoutAndStderrApartAndReportsTheExitCode) {
  const ChildProcessResult r = run_child_process({"sh", "-c", "printf 17; printf 'warning: x' >&2; exit 3"});
  EXPECT_TRUE(r.started);
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_EQ(r.out, "17");
  EXPECT_EQ(r.err, "warning: x");
}

TEST(ChildProcess, PassesEachArgumentAsOneWordWithoutAShell) {
  const std::string hostile = "a b; $(touch PWNED) `id` 'q' \"d\"\nnext line %j";
  const ChildProcessResult r = run_child_process({"printf", "%s|", hostile, ""});
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.out, hostile + "||");
}

TEST(ChildProcess, ReadsLargeOutputOnBothStreamsWithoutBlocking) {
  // 1 MB on each stream, more than a pipe holds: reading one while the child fills the other
  // would hang.
  const ChildProcessResult r =
      run_child_process({"sh", "-c", "head -c 1000000 /dev/zero; head -c 1000000 /dev/zero >&2; echo done"});
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.out.size(), 1000005u);
  EXPECT_EQ(r.err.size(), 1000000u);
}

TEST(ChildProcess, SaysWhenTheProgramDoesNotExist) {
  const ChildProcessResult r = run_child_process({"no-such-program-cartpole-test"});
  EXPECT_FALSE(r.started);
  EXPECT_EQ(r.err, "No such file or directory");
}

TEST(ChildProcess, ReportsTheSignalThatEndedIt) {
  const ChildProcessResult r = run_child_process({"sh", "-c", "kill -TERM $$"});
  EXPECT_TRUE(r.started);
  EXPECT_EQ(r.exit_code, -1);
  EXPECT_EQ(r.signal, 15);
}

}  // namespace
}  // namespace cartpole
