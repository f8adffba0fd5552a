// What `cartpole margins` writes: the table on stdout, DIR/summary.json and DIR/report.html (the
// measured margins as bars beside the predicted ones with the tolerance, the region polygon over
// its pass map with the Lyapunov estimate, and the command that reproduces each boundary run).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "src/margins/margin_study.h"
#include "src/margins/region_of_attraction.h"

namespace cartpole {

// Either may be null (a region-only or margins-only invocation).
std::string margins_table(const MarginStudy* study, const RegionOfAttraction* region);
nlohmann::ordered_json margins_summary_json(const MarginStudy* study, const RegionOfAttraction* region,
                                            const std::string& scenario_file, const std::string& command);
std::string margins_report_html(const MarginStudy* study, const RegionOfAttraction* region,
                                const std::string& scenario_file, const std::string& command);

}  // namespace cartpole
