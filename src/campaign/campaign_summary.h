// DIR/summary.json from a campaign database: per configuration the pass rate with its 95 % Wilson
// score interval, the count of each status, per-metric quantiles, the worst runs by each
// criterion; with `compare`, the paired outcome table and per-metric paired differences.
#pragma once

#include <nlohmann/json.hpp>

#include "src/campaign/campaign_database.h"

namespace cartpole {

struct WilsonInterval {
  double low = 0.0, high = 1.0;
};
// The 95 % Wilson score interval of `passed` successes in `runs` trials (z = 1.959964).
WilsonInterval wilson_interval(long long passed, long long runs);

// The q-quantile (0..1) of sorted values, linear between order statistics (Hyndman–Fan type 7).
double quantile(const std::vector<double>& sorted, double q);

nlohmann::ordered_json campaign_summary(const CampaignDatabase& database);

// Writes DIR/summary.json (atomically).
void write_campaign_summary(const CampaignDatabase& database, const std::string& directory);

}  // namespace cartpole
