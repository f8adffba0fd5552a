// The runner's loop for a campaign with a search axis: the shard's grid points (point % shards ==
// shard − 1, every probe of a point in one shard), in parallel across N workers and sequential
// within a point, each probe's value derived from the point's earlier probes (search_point), every
// probe committed as a row as it finishes and each concluded point's result in `searches`. A
// resume derives every point's state from its rows and runs only what is missing.
#pragma once

#include "src/campaign/campaign_database.h"
#include "cartpole/campaign/campaign_runner.h"

namespace cartpole {

// `database` is open for `campaign` (run_campaign holds the directory's lock).
CampaignRunReport run_search_campaign(const Campaign& campaign, CampaignDatabase& database,
                                      const CampaignRunOptions& options);

}  // namespace cartpole
