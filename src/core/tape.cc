#include "cartpole/core/tape.h"

namespace cartpole {

int Tape::controller_channel(const std::string& name) const {
  for (size_t i = 0; i < controller_channels.size(); ++i) {
    if (controller_channels[i] == name) return static_cast<int>(i);
  }
  return -1;
}

}  // namespace cartpole
