// `cartpole run` end to end: outcomes that are the run's, not the input's.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "tests/support/cartpole_command.h"
#include "tests/support/temp_files.h"

namespace cartpole {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

// Diverged at its first step (a start at Bullet's velocity clamp): one telemetry row, nothing to
// plot or animate. That is the run's outcome, exit 3 like any early end, with the outputs written.
TEST(RunCommand, ARunEndingAtItsFirstStepSkipsPlotsAndVideoAndExitsThree) {
  const fs::path out = cartpole::testing::fresh_directory("run_ending_at_first_step") / "run";
  const cartpole::testing::CommandResult r = cartpole::testing::run_cartpole(
      "run scenarios/paper_case2.yaml --set initial_state.theta_dot=1e9 --set duration=1 --plots --video --quiet "
      "--out " + out.string());
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_THAT(r.output, HasSubstr("diverged at t = 0 s: the pole angular velocity reached the engine's velocity clamp"));
  EXPECT_THAT(r.output, HasSubstr("plots and video skipped: the run ended at t = 0 s with a single telemetry row"));
  EXPECT_TRUE(fs::is_regular_file(out / "metrics.json"));
  EXPECT_TRUE(fs::is_regular_file(out / "telemetry.csv"));
  EXPECT_FALSE(fs::exists(out / "plots"));
  EXPECT_FALSE(fs::exists(out / "video.mp4"));
}

}  // namespace
}  // namespace cartpole
