// Small text helpers shared by every message that lists names.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace cartpole {

// "a, b, c" (or with another separator); "" for no items.
inline std::string join(const std::vector<std::string>& items, std::string_view separator = ", ") {
  std::string out;
  for (size_t i = 0; i < items.size(); ++i) {
    if (i > 0) out += separator;
    out += items[i];
  }
  return out;
}

}  // namespace cartpole
