// The "search" part of summary.json for a campaign with a search axis: the axis, and per grid
// point its grid values and its search's result (outcome, direction, final bracket, boundary,
// runs used, or the refusal's message; "searching" for a point not finished yet).
#pragma once

#include <nlohmann/json.hpp>

#include "src/campaign/campaign_database.h"

namespace cartpole {

// Null for a campaign without a search axis.
nlohmann::ordered_json search_summary(const CampaignDatabase& database);

}  // namespace cartpole
