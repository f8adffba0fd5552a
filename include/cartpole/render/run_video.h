// The video of a run, end to end: validates the video settings, samples the tape at the frame
// rate, renders each frame (SceneRenderer) and streams it to an MP4 encoder or a PNG sequence.
// Memory does not grow with the video's length: one frame buffer is reused throughout.
// `cartpole run --video` and `cartpole render RUN_DIR` both come here.
#pragma once

#include <atomic>
#include <string>
#include <vector>

#include "cartpole/model/model_description.h"
#include "cartpole/core/disturbance_drawing.h"
#include "cartpole/core/video_settings.h"
#include "cartpole/core/tape.h"

namespace cartpole {

// Throws cartpole::Error naming the field, the accepted range and the value found, e.g.
// "video.width: expected 16-8192 pixels, got 0".
void validate_video_settings(const VideoSettings& settings);

// DIR/video.mp4, or DIR/frames for the PNG sequence.
std::string default_video_path(const std::string& run_directory, const VideoSettings& settings);

struct VideoStatistics {
  long frames = 0;
  double render_seconds = 0.0;  // wall time in the renderer
  double total_seconds = 0.0;   // wall time including encoding and file output
};

// Writes the video of `tape` (a run on `model`, with one drawing per disturbance column, titled
// `title` in the HUD and in messages) to `output_path` atomically: on any failure nothing is left
// at `output_path` (nor a temporary file). Throws cartpole::Error; cartpole::Interrupted when
// `interrupt` is set between two frames (a long video stops within a frame, not at its end).
VideoStatistics write_run_video(const ModelDescription& model, std::vector<DisturbanceDrawing> disturbances,
                                const std::string& title, const Tape& tape, const VideoSettings& settings,
                                const std::string& output_path, const std::atomic<bool>* interrupt = nullptr);

}  // namespace cartpole
