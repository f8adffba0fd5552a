// The video of a run, end to end: validates the video settings, samples the tape at the frame
// rate, renders each frame (SceneRenderer) and streams it to an MP4 encoder or a PNG sequence.
// Memory does not grow with the video's length: with one thread one frame buffer is reused
// throughout; with several, each renders with its own OSMesa context into a reorder buffer of
// 2 * threads frames feeding the one encoder in frame order (render/parallel_frames.h), and the
// frames are bit-identical to one thread's. `cartpole run --video`, `cartpole render RUN_DIR` and
// the campaign report's videos all come here.
#pragma once

#include <atomic>
#include <string>
#include <vector>

#include "cartpole/model/model_description.h"
#include "cartpole/core/disturbance_drawing.h"
#include "src/core/video_settings.h"
#include "cartpole/core/tape.h"

namespace cartpole {

// Throws cartpole::Error naming the field, the accepted range and the value found, e.g.
// "video.width: expected 16-8192 pixels, got 0".
void validate_video_settings(const VideoSettings& settings);

// DIR/video.mp4, or DIR/frames for the PNG sequence.
std::string default_video_path(const std::string& run_directory, const VideoSettings& settings);

// The default of --threads: 1 (llvmpipe renders on every core already; see run_video.cc).
int default_video_threads();

struct VideoStatistics {
  long frames = 0;
  int threads = 1;              // render threads used (at most the frame count)
  std::string gl_renderer;      // glGetString(GL_RENDERER): llvmpipe, softpipe or a GPU driver
  double render_seconds = 0.0;  // wall time in the renderer, summed over the render threads
  double total_seconds = 0.0;   // wall time including encoding and file output
};

// Writes the video of `tape` (a run on `model`, with one drawing per disturbance column, titled
// `title` in the HUD and in messages) to `output_path` atomically: on any failure nothing is left
// at `output_path` (nor a temporary file). Throws cartpole::Error; cartpole::Interrupted when
// `interrupt` is set between two frames (a long video stops within a frame, not at its end).
// `threads` outside 1-kMaxVideoThreads is a cartpole::Error.
VideoStatistics write_run_video(const ModelDescription& model, std::vector<DisturbanceDrawing> disturbances,
                                const std::string& title, const Tape& tape, const VideoSettings& settings,
                                const std::string& output_path, const std::atomic<bool>* interrupt = nullptr,
                                int threads = 1);

}  // namespace cartpole
