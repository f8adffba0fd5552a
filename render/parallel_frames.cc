#include "render/parallel_frames.h"

#include <algorithm>
#include <chrono>
#include <cstring>

#include "cartpole/core/error.h"

namespace cartpole {

ParallelFrames::ParallelFrames(FrameSampler& sampler, int threads, std::size_t frame_bytes,
                               const MakeRenderer& make_renderer)
    : sampler_(sampler),
      frame_count_(sampler.frame_count()),
      slot_count_(2L * std::max(1, threads)),
      frame_bytes_(frame_bytes) {
  slots_.assign(static_cast<size_t>(slot_count_), std::vector<std::uint8_t>(frame_bytes));
  slot_filled_.assign(static_cast<size_t>(slot_count_), 0);
  try {
    for (int i = 0; i < std::max(1, threads); ++i) {
      workers_.emplace_back([this, make_renderer] { work(make_renderer); });
    }
  } catch (...) {
    stop();
    throw;
  }
}

ParallelFrames::~ParallelFrames() { stop(); }

void ParallelFrames::stop() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  slot_freed_.notify_all();
  for (std::thread& worker : workers_) {
    if (worker.joinable()) worker.join();
  }
}

void ParallelFrames::work(const MakeRenderer& make_renderer) {
  using Clock = std::chrono::steady_clock;
  try {
    const std::unique_ptr<SceneRenderer> renderer = make_renderer();
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      if (gl_renderer_.empty()) gl_renderer_ = renderer->gl_renderer();
    }
    for (;;) {
      long frame = 0;
      FrameState state;
      {
        std::unique_lock<std::mutex> lock(mutex_);
        slot_freed_.wait(lock, [this] {
          return stopping_ || next_claim_ >= frame_count_ || next_claim_ < released_ + slot_count_;
        });
        if (stopping_ || next_claim_ >= frame_count_) break;
        frame = next_claim_++;
        state = sampler_.sample(frame);  // the sampler walks the tape once: frames in order
      }
      const auto before = Clock::now();
      renderer->render(state);
      const std::chrono::duration<double> rendering = Clock::now() - before;
      // The slot is this worker's until the caller has taken the frame: copied outside the lock.
      const size_t slot = static_cast<size_t>(frame % slot_count_);
      std::memcpy(slots_[slot].data(), renderer->rgba(), frame_bytes_);
      {
        const std::lock_guard<std::mutex> lock(mutex_);
        slot_filled_[slot] = 1;
        render_seconds_ += rendering.count();
        ++frames_rendered_;
      }
      frame_ready_.notify_all();
    }
  } catch (...) {
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      if (!error_) error_ = std::current_exception();
      stopping_ = true;
    }
    frame_ready_.notify_all();
    slot_freed_.notify_all();
  }
}

const std::uint8_t* ParallelFrames::next_frame() {
  std::unique_lock<std::mutex> lock(mutex_);
  if (next_handout_ >= frame_count_) throw Error("video: asked for frame " + std::to_string(next_handout_) +
                                                 " of a " + std::to_string(frame_count_) + "-frame video");
  if (released_ < next_handout_) {  // the caller is done with the frame it had
    slot_filled_[static_cast<size_t>(released_ % slot_count_)] = 0;
    ++released_;
    slot_freed_.notify_all();
  }
  const size_t slot = static_cast<size_t>(next_handout_ % slot_count_);
  frame_ready_.wait(lock, [this, slot] { return error_ || slot_filled_[slot] != 0; });
  if (error_) std::rethrow_exception(error_);
  ++next_handout_;
  return slots_[slot].data();
}

std::string ParallelFrames::gl_renderer() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return gl_renderer_;
}

long ParallelFrames::frames_rendered() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return frames_rendered_;
}

double ParallelFrames::render_seconds() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return render_seconds_;
}

}  // namespace cartpole
