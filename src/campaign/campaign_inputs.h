// The campaign checked against its base scenario, and the files its runs read (campaign_file.cc).
#pragma once

#include <string>
#include <vector>

#include "cartpole/campaign/campaign_file.h"

namespace cartpole {

// One key path inside the other ("initial_state" and "initial_state.theta", "disturbances" and
// "disturbances[0].magnitude"), or the same: the two would override each other, one silently.
bool keys_overlap(const std::string& a, const std::string& b);

// Loads the base scenario alone, with each axis's first value (or its distribution's centre),
// with the compare overrides, with both, and with every other listed value that is not a number
// (which may name a model, a nominal URDF or a plugin), so that a key the base does not take, a
// compare that no varied value loads with, or a file that does not load fails here, at its line,
// not in run 4711. Returns every file those scenarios read, sorted by path, with its SHA-256.
// `base_where` and `compare_where`: "file:line: key" of the campaign's base and compare keys.
std::vector<InputFile> check_against_base(Campaign& campaign, const std::string& base_where,
                                          const std::string& compare_where);

}  // namespace cartpole
