// A video's frames rendered on several threads and handed out in frame order. The tape is
// recorded before the video, so every frame's state is known in advance: each worker thread owns
// a SceneRenderer (its own OSMesa context, current on that thread only), claims the next frame,
// renders it and copies it into a slot of a reorder buffer; the caller takes the frames in order.
// A worker claims frame k only while k < (next frame to hand out) + slot count, so at most
// 2 * threads frames exist at once: memory is flat in the video's length.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "render/frame_sampler.h"
#include "render/scene_renderer.h"

namespace cartpole {

class ParallelFrames {
 public:
  using MakeRenderer = std::function<std::unique_ptr<SceneRenderer>()>;

  // Starts `threads` workers (at least 1), each calling `make_renderer` on its own thread; frames
  // are `frame_bytes` long. `sampler` is read under the lock, in frame order, and must outlive
  // this object.
  ParallelFrames(FrameSampler& sampler, int threads, std::size_t frame_bytes, const MakeRenderer& make_renderer);
  // Stops the workers (each finishes the frame it is drawing) and joins them.
  ~ParallelFrames();
  ParallelFrames(const ParallelFrames&) = delete;
  ParallelFrames& operator=(const ParallelFrames&) = delete;

  // Waits for the next frame (0, 1, ... in order) and returns it: width*height*4 bytes, bottom
  // row first, valid until the next call. Rethrows the first error a worker met (a renderer that
  // cannot be set up, say). Call at most sampler.frame_count() times.
  const std::uint8_t* next_frame();

  // The GL renderer string of the workers' contexts (known once a frame has been handed out).
  std::string gl_renderer() const;
  // Wall time spent rendering, summed over the workers.
  double render_seconds() const;
  // Frames rendered so far (handed out or waiting in the reorder buffer).
  long frames_rendered() const;

 private:
  void work(const MakeRenderer& make_renderer);
  void stop();

  FrameSampler& sampler_;
  const long frame_count_;
  const long slot_count_;
  const std::size_t frame_bytes_;
  mutable std::mutex mutex_;
  std::condition_variable frame_ready_;  // a slot was filled, or a worker failed
  std::condition_variable slot_freed_;   // the caller took a frame, or stopping
  std::vector<std::vector<std::uint8_t>> slots_;  // frame k in slots_[k % slot_count_]
  std::vector<char> slot_filled_;  // slots_[i] holds a rendered frame not yet handed out
  long next_claim_ = 0;    // the next frame a worker will take
  long next_handout_ = 0;  // the next frame the caller will get
  long released_ = 0;      // frames whose slots are free again (the caller holds at most one)
  bool stopping_ = false;
  std::exception_ptr error_;
  std::string gl_renderer_;
  double render_seconds_ = 0.0;
  long frames_rendered_ = 0;
  std::vector<std::thread> workers_;
};

}  // namespace cartpole
