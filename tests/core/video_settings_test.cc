// The bounds a scenario's outputs.video must meet whether or not the run makes a video.
#include "src/core/video_settings.h"

#include <gtest/gtest.h>

namespace cartpole {
namespace {

std::string problem_with(void (*change)(VideoSettings&)) {
  VideoSettings settings;
  change(settings);
  const std::optional<VideoSettingsProblem> problem = find_video_settings_problem(settings);
  return problem ? problem->field + ": " + problem->message : "(none)";
}

TEST(VideoSettings, TheDefaultsAndTheEndsOfEachRangeAreAccepted) {
  EXPECT_EQ(problem_with([](VideoSettings&) {}), "(none)");
  EXPECT_EQ(problem_with([](VideoSettings& s) { s.fps = 1.0; }), "(none)");
  EXPECT_EQ(problem_with([](VideoSettings& s) { s.fps = 240.0; }), "(none)");
  EXPECT_EQ(problem_with([](VideoSettings& s) { s.width = 16, s.height = 8192; }), "(none)");
  EXPECT_EQ(problem_with([](VideoSettings& s) { s.format = "png", s.width = 641; }), "(none)");
}

TEST(VideoSettings, EachBoundNamesItsField) {
  EXPECT_EQ(problem_with([](VideoSettings& s) { s.fps = 1e-300; }),
            "fps: expected 1 to 240 frames per second of sim time, got 1e-300");
  EXPECT_EQ(problem_with([](VideoSettings& s) { s.fps = 1000.0; }),
            "fps: expected 1 to 240 frames per second of sim time, got 1000");
  EXPECT_EQ(problem_with([](VideoSettings& s) { s.width = 8194; }), "width: expected 16-8192 pixels, got 8194");
  EXPECT_EQ(problem_with([](VideoSettings& s) { s.height = 481; }).substr(0, 38),
            "height: H.264 yuv420p needs even sizes");
  EXPECT_EQ(problem_with([](VideoSettings& s) { s.fov_deg = 170.0; }),
            "fov_deg: expected a vertical field of view in (0, 170) degrees, got 170");
  EXPECT_EQ(problem_with([](VideoSettings& s) { s.preset = "warp"; }).substr(0, 31), "preset: expected one of ultrafa");
}

}  // namespace
}  // namespace cartpole
