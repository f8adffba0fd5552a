// The user stopped the work (SIGINT or SIGTERM) while it was under way. The message says what was
// left undone, e.g. "out/video.mp4: interrupted at frame 120 of 600: the video was not written".
// Whoever throws it has removed its partial output; the CLI exits 3, as for any early end.
#pragma once

#include "cartpole/core/error.h"

namespace cartpole {

class Interrupted : public Error {
 public:
  explicit Interrupted(const std::string& message) : Error(message) {}
};

}  // namespace cartpole
