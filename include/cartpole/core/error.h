// Errors for bad user input (files, fields, options). Broken internal invariants use CARTPOLE_DEMAND
// instead (cartpole/core/demand.h; the Drake split between DRAKE_THROW_UNLESS and DRAKE_DEMAND).
#pragma once

#include <optional>
#include <stdexcept>
#include <string>

#include "cartpole/core/source_location.h"

namespace cartpole {

// A user-facing error. The message says where (file:line, element), what was expected and what
// was found, e.g. "models/x.urdf:23: joint 'hinge': axis must be non-zero (got 0 0 0)".
// A located error keeps its parts: what() is rendered from them as
//   "<location.text()>: <message>[ (<hint>)]<after_hint>"
// and `--error-format json` prints them as fields (src/app/error_output.h, docs/errors.md).
class Error : public std::runtime_error {
 public:
  // An error whose whole text is `message` (no location of its own, or one already in the text).
  explicit Error(const std::string& message) : std::runtime_error(message), message_(message) {}
  // `hint` is a suggestion alone ("did you mean 'rate_hz'?"), rendered in parentheses after the
  // message; `after_hint` continues the sentence ("; known keys here: ...").
  Error(SourceLocation location, std::string message, std::string hint = {}, std::string after_hint = {});

  const std::optional<SourceLocation>& location() const { return location_; }
  // The bare message: what() without the location, the hint and the text after it.
  const std::string& message() const { return message_; }
  const std::string& hint() const { return hint_; }
  // Everything what() says after the location (all of it when there is none).
  std::string text_after_location() const;
  // This error said at `where` instead (a field's error at the scenario line that set the field):
  // the same message, hint and continuation; an unlocated error's whole text becomes the message.
  Error at(SourceLocation where) const;

 private:
  std::optional<SourceLocation> location_;
  std::string message_;
  std::string hint_;
  std::string after_hint_;
};

}  // namespace cartpole
