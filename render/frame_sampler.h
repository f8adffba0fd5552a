// Samples a tape (a row every physics step) at video frame times: frame k shows t = t0 + k/fps,
// the joint state interpolated linearly between the rows around it, the applied force held (the
// tape's inputs are held over each step). A disturbance shows the largest magnitude it had since
// the previous frame, so a pulse shorter than a frame (an impulse) is still drawn.
#pragma once

#include "render/scene_renderer.h"
#include "cartpole/core/tape.h"

namespace cartpole {

class FrameSampler {
 public:
  // Throws cartpole::Error if the tape is empty.
  FrameSampler(const Tape& tape, double fps);

  // round(duration * fps), at least 1: the video lasts the run's duration to within one frame.
  long frame_count() const { return frame_count_; }
  // Frames must be asked for in increasing order (the sampler walks the tape once).
  FrameState sample(long frame);

 private:
  const Tape& tape_;
  double fps_;
  long frame_count_ = 1;
  size_t row_ = 0;          // last row with t <= the frame time
  size_t next_unseen_ = 0;  // first row not yet covered by a frame
};

}  // namespace cartpole
