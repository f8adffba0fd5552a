#include "src/campaign/search_summary.h"

#include "src/campaign/run_plan.h"
#include "src/core/number_format.h"
#include "src/campaign/search_axis.h"

namespace cartpole {

nlohmann::ordered_json search_summary(const CampaignDatabase& database) {
  const Campaign& campaign = database.campaign();
  const CampaignAxis* search = campaign.search_axis();
  if (search == nullptr) return nullptr;
  nlohmann::ordered_json j = {{"key", search->key},
                              {"lower", search->lower},
                              {"upper", search->upper},
                              {"tolerance", search->tolerance},
                              {"prescan_points", kSearchPrescanPoints},
                              {"probe_slots", campaign.runs_per_point()}};
  nlohmann::ordered_json points = nlohmann::ordered_json::array();
  const std::vector<PointSearch> states = database.search_states();
  for (size_t point = 0; point < states.size(); ++point) {
    const PointSearch& s = states[point];
    // The point's grid values: those of its first slot (the searched value is any: not shown).
    const PlannedRun first =
        plan_run(campaign, static_cast<long long>(point) * campaign.runs_per_point(), format_double(search->lower));
    nlohmann::ordered_json values = nlohmann::ordered_json::object();
    for (const auto& [key, value] : first.values) {
      if (key != search->key) values[key] = value;
    }
    nlohmann::ordered_json p = {{"point", point}, {"values", values}, {"outcome", to_string(s.outcome)},
                                {"runs_used", s.runs_used}};
    if (s.outcome == SearchOutcome::found) {
      p["direction"] = s.low_passes ? "passes below" : "passes above";
      p["lower"] = s.lower;
      p["upper"] = s.upper;
      p["boundary"] = s.boundary();
    }
    if (!s.message.empty()) p["message"] = s.message;
    points.push_back(p);
  }
  j["points"] = points;
  return j;
}

}  // namespace cartpole
