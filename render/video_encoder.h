// H.264 (libx264 through libavcodec), yuv420p, in an MP4 container, in-process: no ffmpeg
// subprocess. Frame k has pts k in a 1/fps time base and a duration of one frame, so players and
// ffprobe agree that N frames last N/fps s (engine-notes.md, Video). RGBA -> YUV420P by swscale,
// flipping the bottom-up OSMesa frame with a negative stride. Conversion and encoding run on a
// worker thread fed through a one-frame slot, so the caller renders frame k+1 while frame k is
// encoded (the overlap a pipe into the ffmpeg CLI gets from being another process), with memory
// bounded by two frames.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <exception>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "render/frame_sink.h"

namespace cartpole {

struct VideoEncoderOptions {
  int width = 640;   // even (x264's yuv420p needs even sizes; odd sizes are refused, not padded)
  int height = 480;  // even
  double fps = 30.0;
  int crf = 23;                     // 0-51
  std::string preset = "veryfast";  // an x264 preset
};

class VideoEncoder final : public FrameSink {
 public:
  // Opens `path`'s temporary sibling for writing. Throws cartpole::Error naming the path when it
  // cannot be written, or naming the option that libx264 refuses.
  VideoEncoder(const std::string& path, const VideoEncoderOptions& options);
  ~VideoEncoder() override;
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  // Copies the frame into the slot (waiting while the slot is full) and returns. An encoding
  // error on the worker is rethrown here or by finish().
  void write_frame(const std::uint8_t* rgba) override;
  // Drains the encoder, writes the MP4 trailer and renames the file to `path`.
  void finish() override;

 private:
  struct State;
  void drain(bool flushing);
  void encode(const std::uint8_t* rgba);
  void work();
  void stop_worker();
  std::string path_;
  std::string temporary_path_;
  VideoEncoderOptions options_;
  std::unique_ptr<State> state_;
  long frame_index_ = 0;
  bool finished_ = false;

  std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<std::uint8_t> slot_;     // the frame handed to the worker
  std::vector<std::uint8_t> working_;  // the frame the worker is encoding
  bool slot_full_ = false;
  bool stopping_ = false;
  std::exception_ptr worker_error_;
  std::thread worker_;
};

}  // namespace cartpole
