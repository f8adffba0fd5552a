// Decimal text of doubles in the shortest form that reads back to the same value, so written
// files are exact and identical run to run ("nan", "inf", "-inf" for non-finite values).
#pragma once

#include <charconv>
#include <cmath>
#include <cstdio>
#include <string>

namespace cartpole {

inline std::string format_double(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

// Nine significant digits for audits meant to be read (check-model); rounding noise of rotations
// (1e-19 kg·m², -0) shows as 0, since it carries no information there.
inline std::string format_audit_number(double value) {
  if (std::abs(value) < 1e-15) value = 0.0;
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.9g", value);
  return buffer;
}

}  // namespace cartpole
