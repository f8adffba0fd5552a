// The alternative to MP4: a directory of numbered PNG frames (frame_000000.png, ...) via
// libpng's simplified API. Frames go to a temporary sibling directory that replaces the target
// in finish(); an existing target may only hold earlier frame_*.png files (they are replaced).
#pragma once

#include <string>

#include "render/frame_sink.h"

namespace cartpole {

class PngSequenceWriter final : public FrameSink {
 public:
  // Throws cartpole::Error naming the directory when it cannot be created or holds other files.
  PngSequenceWriter(const std::string& directory, int width, int height);
  ~PngSequenceWriter() override;
  PngSequenceWriter(const PngSequenceWriter&) = delete;
  PngSequenceWriter& operator=(const PngSequenceWriter&) = delete;

  void write_frame(const std::uint8_t* rgba) override;
  void finish() override;

 private:
  std::string directory_;
  std::string temporary_directory_;
  int width_;
  int height_;
  long frame_index_ = 0;
  bool finished_ = false;
};

}  // namespace cartpole
