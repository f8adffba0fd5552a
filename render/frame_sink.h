// Where rendered frames go, one at a time (streamed: nothing accumulates). Implementations write
// to a temporary name and publish it only in finish(); destroyed unfinished, they remove it, so a
// failed or interrupted render never leaves a partial output behind.
#pragma once

#include <cstdint>

namespace cartpole {

class FrameSink {
 public:
  virtual ~FrameSink() = default;
  // `rgba`: width*height*4 bytes, bottom row first (as OSMesa leaves it).
  virtual void write_frame(const std::uint8_t* rgba) = 0;
  // Flushes and publishes the output under its final name.
  virtual void finish() = 0;
};

}  // namespace cartpole
