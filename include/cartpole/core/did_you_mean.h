// "Did you mean" hints for misspelled names (keys, kinds, types).
#pragma once

#include <string>
#include <vector>

namespace cartpole {

// Edit distance (insertions, deletions, substitutions) between two strings.
size_t edit_distance(const std::string& a, const std::string& b);

// The candidate closest to `word` if it is close enough to be a likely misspelling, else "".
std::string closest_match(const std::string& word, const std::vector<std::string>& candidates);

// " (did you mean 'x'?)" or "" when nothing is close.
std::string did_you_mean(const std::string& word, const std::vector<std::string>& candidates);
// The same hint alone, "did you mean 'x'?" or "": for Error's hint (cartpole/core/error.h).
std::string did_you_mean_hint(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace cartpole
