// Test helper: what libavformat/libavcodec read back from a video file (independently of the
// encoder under test), decoding every frame to count them.
#pragma once

#include <string>

namespace cartpole::testing {

struct Mp4Probe {
  std::string container;     // e.g. "mov,mp4,m4a,3gp,3g2,mj2"
  std::string codec;         // e.g. "h264"
  std::string pixel_format;  // e.g. "yuv420p"
  int width = 0;
  int height = 0;
  long decoded_frames = 0;
  double stream_duration = 0.0;     // s, from the stream's time base
  double container_duration = 0.0;  // s, what ffprobe shows as "Duration"
  double frame_rate = 0.0;          // avg_frame_rate
};

// Throws std::runtime_error if the file cannot be opened or decoded.
Mp4Probe probe_video(const std::string& path);

}  // namespace cartpole::testing
