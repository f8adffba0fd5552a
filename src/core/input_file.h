// Reads a whole input file (a URDF, scenario, campaign, golden or JSON file) after checking that
// it is one: a regular file, not a directory, nor a device or FIFO (/dev/zero, /dev/stdin) that
// could be read forever, and at most kMaxInputFileBytes, so a wrong path cannot exhaust memory.
// Telemetry is streamed line by line instead (its size grows with the run).
#pragma once

#include <cstdint>
#include <string>

namespace cartpole {

inline constexpr std::uintmax_t kMaxInputFileBytes = std::uintmax_t{64} << 20;  // 64 MiB

// Throws cartpole::Error "<path>: cannot open <what>: <why>" (no such file, a directory, not a
// regular file, larger than 64 MiB, not readable), e.g. what = "URDF file", or "<path>: <what>
// is not UTF-8 text: line L, column C (byte 0xFF)".
std::string read_input_file(const std::string& path, const std::string& what);

// The same checks without reading, for readers that stream: throws as read_input_file does,
// except for the size.
void require_regular_file(const std::string& path, const std::string& what);

}  // namespace cartpole
