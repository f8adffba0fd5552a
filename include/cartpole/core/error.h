// Errors for bad user input (files, fields, options). Broken internal invariants use CARTPOLE_DEMAND
// instead (src/core/demand.h; the Drake split between DRAKE_THROW_UNLESS and DRAKE_DEMAND).
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

namespace cartpole {

// Where a bad value was written: a file position and the field's dotted key path. Errors carry it
// as data (cartpole::Error::location()) so that the text form and `--error-format json` come
// from the same fields and no code has to take a message apart to learn where it points.
struct SourceLocation {
  std::string file = {};  // as the user named it; empty: not in a file (a controller field alone)
  int line = 0;      // 1-based; 0 = unknown
  int column = 0;    // 1-based; 0 = unknown
  // The field: a dotted path ("controller.rate_hz", "disturbances[0].kind"), "--set plant.dt" for
  // a value given on the command line, a URDF element ("joint 'hinge'"), or an option ("--workers").
  std::string key = {};
  // What the key lies inside when the file's lines do not say: the --set that gave a containing
  // value whole ("--set disturbances"; `key` is the path inside it), or a model built in memory
  // ("model 'x'"). Rendered between the position and the key.
  std::string via = {};

  // "file:line:column: via: key", each part left out when unknown ("file: key", "key", "file:12").
  std::string text() const;
  // The same place, naming another field of it (a field of a value given at this key).
  SourceLocation with_key(std::string other_key) const {
    SourceLocation copy = *this;
    copy.key = std::move(other_key);
    return copy;
  }
};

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
