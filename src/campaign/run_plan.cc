#include "src/campaign/run_plan.h"

#include <charconv>

#include "cartpole/core/error.h"
#include "src/campaign/distribution_registry.h"
#include "src/campaign/split_mix64.h"

namespace cartpole {
namespace {

// The stream of one run: the campaign seed and the index mixed through one SplitMix64 step each.
SplitMix64 stream_of(std::uint64_t campaign_seed, long long index) {
  SplitMix64 mix(campaign_seed);
  const std::uint64_t key = mix.next() ^ static_cast<std::uint64_t>(index) * 0xD1B54A32D192ED03ULL;
  return SplitMix64(SplitMix64(key).next());
}

}  // namespace

std::vector<std::string> PlannedRun::overrides(const Campaign& campaign, bool compare) const {
  std::vector<std::string> list;
  bool seed_varied = false;
  for (const auto& [key, value] : values) {
    list.push_back(key + "=" + value);
    seed_varied = seed_varied || key == "seed";
  }
  if (!seed_varied) list.push_back("seed=" + std::to_string(seed));
  if (compare) {
    for (const auto& [key, value] : campaign.compare) list.push_back(key + "=" + value);
  }
  return list;
}

PlannedRun plan_run(const Campaign& campaign, long long index, const std::string& search_value) {
  if (index < 0 || index >= campaign.runs()) {
    throw Error(campaign.file + ": run " + std::to_string(index) + " does not exist (the campaign has runs 0 to " +
                std::to_string(campaign.runs() - 1) + ")");
  }
  const CampaignAxis* search = campaign.search_axis();
  if ((search != nullptr) == search_value.empty()) {
    throw Error(campaign.file + ": run " + std::to_string(index) +
                (search != nullptr ? ": its value of the search key '" + search->key +
                                         "' follows from the earlier probes of its point; it must be given"
                                   : ": a value for a search key, but the campaign has no search axis"));
  }
  PlannedRun run;
  run.index = index;
  const long long per_point = campaign.runs_per_point();
  long long point = index / per_point;
  // A search's probes of one point share its seed (the stream of its first slot): they differ in
  // the searched value alone.
  SplitMix64 rng = stream_of(campaign.seed, search != nullptr ? point * per_point : index);
  // The scenario seed is the first draw (a 31-bit value: scenario seeds are read as integers).
  run.seed = rng.next() >> 33;
  // Grid coordinates, the last grid axis varying fastest.
  std::vector<size_t> coordinate(campaign.axes.size(), 0);
  for (size_t a = campaign.axes.size(); a-- > 0;) {
    const CampaignAxis& axis = campaign.axes[a];
    if (!axis.grid()) continue;
    const long long n = static_cast<long long>(axis.values.size());
    coordinate[a] = static_cast<size_t>(point % n);
    point /= n;
  }
  for (size_t a = 0; a < campaign.axes.size(); ++a) {
    const CampaignAxis& axis = campaign.axes[a];
    std::string value;
    switch (axis.kind) {
      case AxisKind::values: value = axis.values[coordinate[a]]; break;
      case AxisKind::random: value = axis.distribution->draw(rng); break;
      case AxisKind::search: value = search_value; break;
    }
    run.values.emplace_back(axis.key, value);
    // A seed axis sets the run's seed: the plan says the seed the run uses (a value that is not a
    // seed makes the scenario invalid, and the run records the drawn one).
    if (axis.key == "seed") {
      std::uint64_t seed = 0;
      const auto [end, error] = std::from_chars(value.data(), value.data() + value.size(), seed);
      if (error == std::errc() && end == value.data() + value.size()) run.seed = seed;
    }
  }
  return run;
}

}  // namespace cartpole
