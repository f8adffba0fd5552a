// The pre-scan of a pass/fail boundary search, classified once for both searches that run one
// (a campaign's `search:` axis, src/campaign/search_axis.cc, and `cartpole margins`,
// src/margins/boundary_search.cc): the outcomes at increasing values of the key either bracket
// one boundary, or do not bracket one (both ends alike), or change more than once (not monotone,
// which is reported, never bisected).
#pragma once

#include <cstddef>
#include <vector>

namespace cartpole {

enum class ScanVerdict { both_pass, both_fail, not_monotone, bracketed };

struct ScanClassification {
  ScanVerdict verdict = ScanVerdict::bracketed;
  size_t change_at = 0;  // bracketed: the outcome changes between values change_at and change_at + 1
};

// `passed`: at least two outcomes, at increasing values.
inline ScanClassification classify_scan(const std::vector<bool>& passed) {
  ScanClassification scan;
  if (passed.front() == passed.back()) {
    scan.verdict = passed.front() ? ScanVerdict::both_pass : ScanVerdict::both_fail;
    return scan;
  }
  size_t changes = 0;
  for (size_t i = 0; i + 1 < passed.size(); ++i) {
    if (passed[i] != passed[i + 1]) {
      ++changes;
      scan.change_at = i;
    }
  }
  if (changes > 1) scan.verdict = ScanVerdict::not_monotone;
  return scan;
}

}  // namespace cartpole
