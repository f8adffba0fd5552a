// `cartpole run` end to end: outcomes that are the run's, not the input's.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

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

// The video's render threads and GL renderer go into run.json (for `run --video` and for
// `render` into the run directory), and the report page names them; telemetry.csv and
// metrics.json (what the output digests cover) are the same as without a video.
TEST(RunCommand, AVideoRecordsItsRenderThreadsAndGlRendererInRunJson) {
  const fs::path root = cartpole::testing::fresh_directory("run_video_records_renderer");
  const std::string run = "run scenarios/lqr_balance.yaml --set duration=0.5 --quiet --out ";
  const cartpole::testing::CommandResult plain = cartpole::testing::run_cartpole(run + (root / "plain").string());
  ASSERT_EQ(plain.exit_code, 0) << plain.output;
  EXPECT_FALSE(nlohmann::json::parse(cartpole::testing::read_file(root / "plain" / "run.json")).contains("video"));
  const cartpole::testing::CommandResult filmed =
      cartpole::testing::run_cartpole(run + (root / "filmed").string() + " --video --threads 2");
  ASSERT_EQ(filmed.exit_code, 0) << filmed.output;
  const nlohmann::json video = nlohmann::json::parse(cartpole::testing::read_file(root / "filmed" / "run.json")).at("video");
  EXPECT_EQ(video.at("file"), "video.mp4");
  EXPECT_EQ(video.at("frames"), 15);
  EXPECT_EQ(video.at("render_threads"), 2);
  const std::string gl_renderer = video.at("gl_renderer").get<std::string>();
  EXPECT_THAT(gl_renderer, HasSubstr("pipe"));  // llvmpipe or softpipe here
  for (const char* file : {"telemetry.csv", "metrics.json"}) {
    EXPECT_EQ(cartpole::testing::read_file(root / "filmed" / file), cartpole::testing::read_file(root / "plain" / file)) << file;
  }

  const cartpole::testing::CommandResult rendered =
      cartpole::testing::run_cartpole("render " + (root / "filmed").string() + " --threads 1");
  ASSERT_EQ(rendered.exit_code, 0) << rendered.output;
  EXPECT_THAT(rendered.output, HasSubstr("15 frames"));
  EXPECT_THAT(rendered.output, HasSubstr("1 render threads, " + gl_renderer));
  const nlohmann::json again = nlohmann::json::parse(cartpole::testing::read_file(root / "filmed" / "run.json")).at("video");
  EXPECT_EQ(again.at("render_threads"), 1);

  const cartpole::testing::CommandResult report = cartpole::testing::run_cartpole("report " + (root / "filmed").string());
  ASSERT_EQ(report.exit_code, 0) << report.output;
  EXPECT_THAT(cartpole::testing::read_file(root / "filmed" / "report.html"),
              HasSubstr("video.mp4: 15 frames rendered on 1 thread by the GL renderer " + gl_renderer));
}

}  // namespace
}  // namespace cartpole
