// Text this tool reads ends up in JSON (metrics.json, run.json, the campaign database's summary)
// and in telemetry headers, which must be UTF-8: invalid text is refused where it is read, with
// its line, column and byte, instead of failing half-way through writing a run directory.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace cartpole {

// Offset of the first byte that does not belong to a well-formed UTF-8 sequence (overlong forms,
// surrogates and code points past U+10FFFF included), or nullopt when all of `text` is UTF-8.
std::optional<std::size_t> first_invalid_utf8(std::string_view text);

// "line 3, column 7 (byte 0xFF)" for that offset, 1-based, columns counted in bytes.
std::string describe_text_position(std::string_view text, std::size_t offset);

}  // namespace cartpole
