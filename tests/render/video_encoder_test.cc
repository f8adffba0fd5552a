// Encodes synthetic frames and reads the file back with libavformat/libavcodec (mp4_probe.cc).
#include "render/video_encoder.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <vector>

#include "cartpole/core/error.h"
#include "tests/render/mp4_probe.h"

namespace cartpole {
namespace {
namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("cartpole_video_encoder_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir / name;
}

std::vector<std::uint8_t> moving_bar(int width, int height, long frame) {
  std::vector<std::uint8_t> rgba(static_cast<size_t>(width) * height * 4, 40);
  const int bar = static_cast<int>(frame * 3 % width);
  for (int r = 0; r < height; ++r) {
    for (int c = bar; c < std::min(width, bar + 8); ++c) {
      std::uint8_t* p = &rgba[4 * (static_cast<size_t>(r) * width + c)];
      p[0] = 230, p[1] = 120, p[2] = 30, p[3] = 255;
    }
  }
  return rgba;
}

TEST(VideoEncoderTest, WritesH264Yuv420pMp4WithTheExpectedFramesSizeAndDuration) {
  const fs::path path = scratch("bar.mp4");
  VideoEncoderOptions options;
  options.width = 96;
  options.height = 64;
  options.fps = 30.0;
  {
    VideoEncoder encoder(path.string(), options);
    for (long k = 0; k < 45; ++k) encoder.write_frame(moving_bar(96, 64, k).data());
    EXPECT_FALSE(fs::exists(path));  // only the temporary exists until finish()
    encoder.finish();
  }
  const testing::Mp4Probe probe = testing::probe_video(path.string());
  EXPECT_NE(probe.container.find("mp4"), std::string::npos);
  EXPECT_EQ(probe.codec, "h264");
  EXPECT_EQ(probe.pixel_format, "yuv420p");
  EXPECT_EQ(probe.width, 96);
  EXPECT_EQ(probe.height, 64);
  EXPECT_EQ(probe.decoded_frames, 45);
  EXPECT_NEAR(probe.frame_rate, 30.0, 1e-9);
  // 45 frames at 30 fps: 1.5 s, exactly (packet durations set), for the stream and the container.
  EXPECT_NEAR(probe.stream_duration, 1.5, 1e-3);
  EXPECT_NEAR(probe.container_duration, 1.5, 1e-3);
  // Nothing else left in the directory (no temporary).
  long files = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator(path.parent_path())) ++files;
  EXPECT_EQ(files, 1);
  fs::remove_all(path.parent_path());
}

TEST(VideoEncoderTest, AnUnfinishedEncoderLeavesNothingBehind) {
  const fs::path path = scratch("abandoned.mp4");
  {
    VideoEncoder encoder(path.string(), VideoEncoderOptions{});
    encoder.write_frame(moving_bar(640, 480, 0).data());
  }  // e.g. the renderer threw
  EXPECT_TRUE(fs::is_empty(path.parent_path()));
  fs::remove_all(path.parent_path());
}

TEST(VideoEncoderTest, AnUnwritablePathIsAnErrorNamingIt) {
  const std::string path = "/nonexistent-directory/video.mp4";
  try {
    VideoEncoder encoder(path, VideoEncoderOptions{});
    FAIL() << "opened " << path;
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

TEST(VideoEncoderTest, OddSizesAreRefusedNotPadded) {
  VideoEncoderOptions options;
  options.width = 641;
  try {
    VideoEncoder encoder(scratch("odd.mp4").string(), options);
    FAIL() << "accepted an odd width";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("even"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("641x480"), std::string::npos) << e.what();
  }
  fs::remove_all(scratch("").parent_path());
}

}  // namespace
}  // namespace cartpole
