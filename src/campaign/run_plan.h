// Which scenario each run of a campaign is: a pure function of (campaign, run index), so any run
// can be reproduced alone, on any machine, in any shard, in any order. The grid point is the run
// index divided by the samples per point (grid axes in file order, the last varying fastest); the
// random draws and the run's seed come from SplitMix64 streams keyed by (campaign seed, index),
// turned into values by each axis's distribution, in axis order (src/campaign/split_mix64.h and
// src/campaign/distributions/: no std:: distribution, whose output differs between standard
// libraries).
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "cartpole/campaign/campaign_file.h"
#include "src/scenario/scenario.h"

namespace cartpole {

struct PlannedRun {
  long long index = 0;
  std::uint64_t seed = 0;  // the scenario seed of this run (sensor noise, random disturbances); a seed axis's value
  std::vector<std::pair<std::string, std::string>> values;  // axis key, YAML text, in axis order
  // --set overrides for load_scenario(): every value, then seed (unless an axis sets seed), then
  // the compare overrides when `compare` is true.
  std::vector<std::string> overrides(const Campaign& campaign, bool compare) const;
};

// Throws cartpole::Error for an index outside [0, campaign.runs()). In a campaign with a search
// axis, the run index is point × probe slots + probe, every probe of a point has the point's seed,
// and the searched key's value is `search_value` (search_point() derives it from the point's earlier
// probes; a campaign without a search axis takes none): an error when it is not given.
PlannedRun plan_run(const Campaign& campaign, long long index, const std::string& search_value = "");

}  // namespace cartpole
