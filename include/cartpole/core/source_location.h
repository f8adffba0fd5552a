// Where a bad value was written: a file position and the field's dotted key path. Errors carry it
// as data (cartpole::Error::location()) so that the text form and `--error-format json` come
// from the same fields and no code has to take a message apart to learn where it points.
#pragma once

#include <string>

namespace cartpole {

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

}  // namespace cartpole
