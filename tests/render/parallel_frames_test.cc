// Frames rendered on several threads, each with its own OSMesa context, come out in frame order
// and bit for bit as one thread renders them; a worker's error reaches the caller; stopping early
// (an interrupted video) joins the workers without waiting for the rest of the video.
#include "render/parallel_frames.h"

#include <gtest/gtest.h>

#include <cstring>
#include <chrono>
#include <memory>
#include <thread>
#include <stdexcept>
#include <vector>

#include "cartpole/core/error.h"
#include "cartpole/model/urdf_loader.h"
#include "tests/render/synthetic_tape.h"

namespace cartpole {
namespace {

class ParallelFramesTest : public ::testing::Test {
 protected:
  ParallelFramesTest() : model_(load_model("models/cartpole.urdf")), tape_(testing::synthetic_tape(1.0, 1e-3, true)) {
    settings_.width = 160;
    settings_.height = 120;
    settings_.fps = 30.0;
    DisturbanceDrawing phi;
    phi.label = "phi";
    drawings_ = {phi};
    scales_.cart_force_reference = 5.0;
    scales_.disturbance_references = {10.0};
  }

  std::unique_ptr<SceneRenderer> make_renderer() const {
    return std::make_unique<SceneRenderer>(model_, drawings_, scales_, settings_, "parallel", 0.0);
  }
  std::size_t frame_bytes() const { return static_cast<std::size_t>(settings_.width * settings_.height * 4); }

  // Every frame of the tape, rendered on the calling thread.
  std::vector<std::vector<std::uint8_t>> one_thread_frames() const {
    FrameSampler sampler(tape_, settings_.fps);
    const std::unique_ptr<SceneRenderer> renderer = make_renderer();
    std::vector<std::vector<std::uint8_t>> frames;
    for (long k = 0; k < sampler.frame_count(); ++k) {
      renderer->render(sampler.sample(k));
      frames.emplace_back(renderer->rgba(), renderer->rgba() + frame_bytes());
    }
    return frames;
  }

  ModelDescription model_;
  Tape tape_;
  VideoSettings settings_;
  std::vector<DisturbanceDrawing> drawings_;
  OverlayScales scales_;
};

TEST_F(ParallelFramesTest, FramesComeInOrderBitForBitAsOneThreadRendersThem) {
  const std::vector<std::vector<std::uint8_t>> expected = one_thread_frames();
  ASSERT_EQ(expected.size(), 30u);
  ASSERT_NE(expected.front(), expected.back());  // the scene moves: frames out of order would differ
  for (int threads : {2, 3, 4}) {
    FrameSampler sampler(tape_, settings_.fps);
    ParallelFrames frames(sampler, threads, frame_bytes(), [this] { return make_renderer(); });
    for (size_t k = 0; k < expected.size(); ++k) {
      const std::uint8_t* frame = frames.next_frame();
      EXPECT_EQ(std::memcmp(frame, expected[k].data(), frame_bytes()), 0) << "frame " << k << ", " << threads << " threads";
    }
    EXPECT_NE(frames.gl_renderer().find("pipe"), std::string::npos) << frames.gl_renderer();  // llvmpipe or softpipe
    EXPECT_GT(frames.render_seconds(), 0.0);
    // Asking past the end is refused, not a wait for a frame that never comes.
    EXPECT_THROW(frames.next_frame(), Error);
  }
}

TEST_F(ParallelFramesTest, AWorkersErrorReachesTheCaller) {
  // Every worker fails to set up (a mesh that cannot be read, say): the caller gets the error
  // instead of a frame, and the destructor still joins the workers.
  FrameSampler sampler(tape_, settings_.fps);
  ParallelFrames frames(sampler, 3, frame_bytes(), []() -> std::unique_ptr<SceneRenderer> {
    throw Error("mesh visual: cannot read it");
  });
  try {
    frames.next_frame();
    ADD_FAILURE() << "expected the worker's error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "mesh visual: cannot read it");
  }
  EXPECT_EQ(frames.frames_rendered(), 0);
}

TEST_F(ParallelFramesTest, WorkersStayAtMostTheSlotCountAheadAndStopEarly) {
  const Tape long_tape = testing::synthetic_tape(60.0, 1e-3, true);  // 1800 frames
  FrameSampler sampler(long_tape, settings_.fps);
  ParallelFrames frames(sampler, 2, frame_bytes(), [this] { return make_renderer(); });
  frames.next_frame();
  frames.next_frame();  // frame 0's slot is free again, frame 1's is the caller's
  // 2 threads, 4 slots: frames 0-4 may be rendered, frame 5 must wait for the caller.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (frames.frames_rendered() < 5 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(200));  // room to overrun the bound, if it could
  EXPECT_EQ(frames.frames_rendered(), 5);
}  // destroyed with 1795 frames to go: the workers stop (a hang here would be a test timeout)

}  // namespace
}  // namespace cartpole
