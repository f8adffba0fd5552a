// Decimal text of doubles in the shortest form that reads back to the same value, so written
// files are exact and identical run to run ("nan", "inf", "-inf" for non-finite values).
#pragma once

#include <charconv>
#include <cmath>
#include <string>

namespace cartpole {

inline std::string format_double(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

}  // namespace cartpole
