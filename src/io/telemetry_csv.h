// telemetry.csv: one row per (decimated) tape row. The header names every column with its unit,
// e.g. "theta [rad]". Numbers are written in the shortest form that reads back to the same
// double, so the same run gives byte-identical files.
#pragma once

#include <functional>
#include <string>

#include "cartpole/core/tape.h"

namespace cartpole {

std::string telemetry_csv(const Tape& tape, int decimation);

// The same text, made from rows given in chunks (a streamed run): every `decimation`-th row of the
// run and always its last one, passed to `emit` in pieces of about 1 MiB. Bytes equal
// telemetry_csv() on the whole tape.
class TelemetryCsvWriter {
 public:
  TelemetryCsvWriter(const Tape& layout, int decimation, std::function<void(const std::string&)> emit);
  void add_rows(const Tape& chunk);
  void finish();  // the run's last row if the decimation skipped it, then the rest of the text

 private:
  void flush_if_large();
  std::function<void(const std::string&)> emit_;
  size_t step_;
  size_t next_row_ = 0;       // the run's index of the chunk's first row
  std::string buffer_;
  std::string last_skipped_;  // the run's latest row, when the decimation did not write it
};

// Reads a telemetry.csv back into a tape (disturbance schedules are not in the file: they come
// from the run's scenario.yaml). Throws cartpole::Error naming the file, line and column on a
// malformed file.
Tape read_telemetry_csv(const std::string& path);

}  // namespace cartpole
