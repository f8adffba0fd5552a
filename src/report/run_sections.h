// Sections the run page and the campaign page's worst runs share.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "src/report/html.h"

namespace cartpole::report_detail {

// metric | value for metrics.json's "metrics" and "controller" objects.
void write_metrics_table(HtmlWriter& html, const nlohmann::ordered_json& metrics_document);

// A golden_check.json document (src/check/check_record.h) as a verdict and a table.
void write_golden_check(HtmlWriter& html, const nlohmann::ordered_json& check, const std::string& origin);

// run.json: model conventions, joint dynamics, controller nominal, then the rest.
void write_provenance(HtmlWriter& html, const nlohmann::ordered_json& run);

}  // namespace cartpole::report_detail
