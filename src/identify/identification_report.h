// DIR/report.html of `cartpole identify`: self-contained (inline CSS and SVG, the style of the
// campaign and margins pages): the parameters with their 95 % intervals, what the data do not
// determine, the combinations, the correlation matrix and singular values, the delay search, the
// solver, and per experiment the measured against the fitted model's x and θ, the residuals and
// the Bullet replay errors.
#pragma once

#include <string>

#include "src/identify/identification.h"

namespace cartpole::identify {

std::string identification_report_html(const IdentificationResult& result);

}  // namespace cartpole::identify
