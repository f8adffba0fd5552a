// Messages that list names: a joined list ("a, b, c") and a "did you mean" hint for a misspelled
// name (keys, kinds, types), the two parts of every "unknown x; known: ..." error.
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

// Edit distance (insertions, deletions, substitutions) between two strings.
size_t edit_distance(const std::string& a, const std::string& b);

// The candidate closest to `word` if it is close enough to be a likely misspelling, else "".
std::string closest_match(const std::string& word, const std::vector<std::string>& candidates);

// " (did you mean 'x'?)" or "" when nothing is close.
std::string did_you_mean(const std::string& word, const std::vector<std::string>& candidates);
// The same hint alone, "did you mean 'x'?" or "": for Error's hint (cartpole/core/error.h).
std::string did_you_mean_hint(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace cartpole
