// A short run's video end to end (tape -> frames -> MP4 or PNGs), and bad video options.
#include "render/run_video.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>

#include "cartpole/core/error.h"
#include "src/core/interrupted.h"
#include "cartpole/model/urdf_loader.h"
#include "tests/render/mp4_probe.h"
#include "tests/render/synthetic_tape.h"

namespace cartpole {
namespace {
namespace fs = std::filesystem;

class RunVideoTest : public ::testing::Test {
 protected:
  RunVideoTest()
      : model_(load_model("models/cartpole.urdf")),
        dir_(fs::temp_directory_path() / ("cartpole_run_video_test_" + std::to_string(::getpid()))) {
    fs::create_directories(dir_);
    DisturbanceDrawing phi;  // a pole torque, drawn at the tip
    phi.label = "phi";
    drawings_ = {phi};
    settings_.width = 128;
    settings_.height = 96;
    settings_.fps = 20.0;
  }
  ~RunVideoTest() override { fs::remove_all(dir_); }

  // The error message of write_run_video with `change` applied to the settings ("" if none).
  std::string error_with(const std::function<void(VideoSettings&)>& change, const std::string& name = "bad.mp4") {
    VideoSettings settings = settings_;
    change(settings);
    try {
      write_run_video(model_, drawings_, "synthetic", testing::synthetic_tape(0.2, 1e-3, true), settings, (dir_ / name).string());
    } catch (const Error& e) {
      return e.what();
    }
    return "";
  }

  ModelDescription model_;
  fs::path dir_;
  std::vector<DisturbanceDrawing> drawings_;
  VideoSettings settings_;
};

TEST_F(RunVideoTest, ARunBecomesAnMp4LastingItsDuration) {
  const Tape tape = testing::synthetic_tape(1.0, 1e-3, true);
  const fs::path path = dir_ / "video.mp4";
  const VideoStatistics stats = write_run_video(model_, drawings_, "synthetic", tape, settings_, path.string());
  EXPECT_EQ(stats.frames, 20);
  const testing::Mp4Probe probe = testing::probe_video(path.string());
  EXPECT_EQ(probe.codec, "h264");
  EXPECT_EQ(probe.pixel_format, "yuv420p");
  EXPECT_EQ(probe.width, 128);
  EXPECT_EQ(probe.height, 96);
  EXPECT_EQ(probe.decoded_frames, 20);
  EXPECT_NEAR(probe.container_duration, 1.0, 1.0 / settings_.fps);
}

TEST_F(RunVideoTest, PngFormatWritesOneNumberedFramePerVideoFrame) {
  settings_.format = "png";
  settings_.width = 65;  // odd sizes are fine for PNGs
  const fs::path frames = dir_ / "frames";
  write_run_video(model_, drawings_, "synthetic", testing::synthetic_tape(0.5, 1e-3, true), settings_, frames.string());
  long count = 0;
  for (const auto& entry : fs::directory_iterator(frames)) {
    EXPECT_EQ(entry.path().extension(), ".png");
    ++count;
  }
  EXPECT_EQ(count, 10);
  EXPECT_TRUE(fs::exists(frames / "frame_000009.png"));
  // Rendering again replaces the earlier frames.
  settings_.fps = 10.0;
  write_run_video(model_, drawings_, "synthetic", testing::synthetic_tape(0.5, 1e-3, true), settings_, frames.string());
  count = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator(frames)) ++count;
  EXPECT_EQ(count, 5);
}

TEST_F(RunVideoTest, BadOptionsGiveTheirMessagesAndLeaveNoFile) {
  EXPECT_EQ(error_with([](VideoSettings& s) { s.width = 0; }), "video.width: expected 16-8192 pixels, got 0");
  EXPECT_EQ(error_with([](VideoSettings& s) { s.height = -480; }), "video.height: expected 16-8192 pixels, got -480");
  EXPECT_EQ(error_with([](VideoSettings& s) { s.width = 100000; }), "video.width: expected 16-8192 pixels, got 100000");
  EXPECT_NE(error_with([](VideoSettings& s) { s.width = 129; }).find("needs even sizes, got 129x96"), std::string::npos);
  EXPECT_EQ(error_with([](VideoSettings& s) { s.camera = "orbit"; }),
            "video.camera: expected follow or fixed, got 'orbit'");
  EXPECT_NE(error_with([](VideoSettings& s) { s.fps = 0.0; }).find("video.fps: expected 1 to 240 frames per second of sim time, got 0"), std::string::npos);
  EXPECT_NE(error_with([](VideoSettings& s) { s.preset = "warp"; }).find("video.preset: expected one of ultrafast"),
            std::string::npos);
  EXPECT_EQ(error_with([](VideoSettings& s) { s.crf = 60; }), "video.crf: expected 0-51, got 60");
  EXPECT_TRUE(fs::is_empty(dir_));
}

TEST_F(RunVideoTest, AnUnwritableOutputIsAnErrorNamingThePath) {
  const std::string message = error_with([](VideoSettings&) {}, "missing-subdirectory/video.mp4");
  EXPECT_NE(message.find("missing-subdirectory/video.mp4: cannot write the video"), std::string::npos) << message;
  EXPECT_TRUE(fs::is_empty(dir_));
}

TEST_F(RunVideoTest, TelemetryThatDoesNotMatchTheScenarioIsRefused) {
  const std::string message = [&] {
    try {
      write_run_video(model_, drawings_, "synthetic", testing::synthetic_tape(0.2, 1e-3, false), settings_,
                      (dir_ / "x.mp4").string());
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string();
  }();
  EXPECT_NE(message.find("lists 1 disturbances but the telemetry has 0"), std::string::npos) << message;
}

std::string file_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST_F(RunVideoTest, SeveralRenderThreadsWriteTheFramesOneThreadWrites) {
  // PNG frames: libpng is deterministic, so equal files are equal RGBA frames.
  settings_.format = "png";
  const Tape tape = testing::synthetic_tape(1.0, 1e-3, true);
  const VideoStatistics one = write_run_video(model_, drawings_, "synthetic", tape, settings_, (dir_ / "one").string());
  EXPECT_EQ(one.threads, 1);
  const VideoStatistics three =
      write_run_video(model_, drawings_, "synthetic", tape, settings_, (dir_ / "three").string(), nullptr, 3);
  EXPECT_EQ(three.threads, 3);
  EXPECT_EQ(three.frames, 20);
  EXPECT_EQ(three.gl_renderer, one.gl_renderer);
  EXPECT_FALSE(one.gl_renderer.empty());
  for (long k = 0; k < 20; ++k) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%06ld.png", k);
    EXPECT_EQ(file_bytes(dir_ / "three" / name), file_bytes(dir_ / "one" / name)) << name;
  }
  // More threads than frames: as many as there are frames.
  const VideoStatistics many =
      write_run_video(model_, drawings_, "synthetic", testing::synthetic_tape(0.1, 1e-3, true), settings_,
                      (dir_ / "many").string(), nullptr, 8);
  EXPECT_EQ(many.frames, 2);
  EXPECT_EQ(many.threads, 2);
}

TEST_F(RunVideoTest, AnMp4FromSeveralRenderThreadsHasEveryFrame) {
  const fs::path path = dir_ / "threads.mp4";
  write_run_video(model_, drawings_, "synthetic", testing::synthetic_tape(1.0, 1e-3, true), settings_, path.string(),
                  nullptr, 2);
  EXPECT_EQ(testing::probe_video(path.string()).decoded_frames, 20);
}

TEST_F(RunVideoTest, RenderThreadsOutOfRangeAreRefused) {
  for (int threads : {0, -1, kMaxVideoThreads + 1}) {
    try {
      write_run_video(model_, drawings_, "synthetic", testing::synthetic_tape(0.2, 1e-3, true), settings_,
                      (dir_ / "t.mp4").string(), nullptr, threads);
      ADD_FAILURE() << threads << " threads accepted";
    } catch (const Error& e) {
      EXPECT_EQ(std::string(e.what()), "synthetic: video render threads: expected 1-256, got " + std::to_string(threads));
    }
  }
  EXPECT_TRUE(fs::is_empty(dir_));
}

TEST_F(RunVideoTest, AnInterruptedVideoOnSeveralThreadsLeavesNoFile) {
  for (int threads : {1, 2}) {
    std::atomic<bool> interrupt{true};
    try {
      write_run_video(model_, drawings_, "synthetic", testing::synthetic_tape(1.0, 1e-3, true), settings_,
                      (dir_ / "v.mp4").string(), &interrupt, threads);
      ADD_FAILURE() << "not interrupted";
    } catch (const Interrupted& e) {
      EXPECT_EQ(std::string(e.what()), (dir_ / "v.mp4").string() + ": interrupted at frame 0 of 20: the video was not written");
    }
    EXPECT_TRUE(fs::is_empty(dir_)) << threads << " threads";
  }
}

TEST_F(RunVideoTest, AMeshThatCannotBeReadFailsTheSameOnSeveralThreads) {
  // Its pole is a package:// mesh, and no package paths are given.
  const ModelDescription with_mesh = load_model("tests/data/urdf/mesh_visuals.urdf");
  std::string messages[2];
  for (int threads : {1, 3}) {
    try {
      write_run_video(with_mesh, drawings_, "synthetic", testing::synthetic_tape(0.2, 1e-3, true), settings_,
                      (dir_ / "m.mp4").string(), nullptr, threads);
      ADD_FAILURE() << "accepted";
    } catch (const Error& e) {
      messages[threads == 1 ? 0 : 1] = e.what();
    }
  }
  EXPECT_NE(messages[0].find("mesh 'package://demo_description/meshes/pole.stl'"), std::string::npos) << messages[0];
  EXPECT_EQ(messages[1], messages[0]);
  EXPECT_TRUE(fs::is_empty(dir_));
}

}  // namespace
}  // namespace cartpole
