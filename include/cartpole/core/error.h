// Errors for bad user input (files, fields, options). Broken internal invariants use CARTPOLE_DEMAND
// instead (cartpole/core/demand.h; the Drake split between DRAKE_THROW_UNLESS and DRAKE_DEMAND).
#pragma once

#include <stdexcept>
#include <string>

namespace cartpole {

// A user-facing error. The message says where (file:line, element), what was expected and what
// was found, e.g. "models/x.urdf:23: joint 'hinge': axis must be non-zero (got 0 0 0)".
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace cartpole
