#include <cmath>

#include "src/scenario/scenario_sections.h"

namespace cartpole {

double finite_number(YamlReader& r, const std::string& key, double default_value, Domain domain,
                     const std::string& unit) {
  const double v = r.number(key, default_value, domain, unit);
  if (!std::isfinite(v)) r.fail(key, "expected a finite number [" + unit + "], got '" + (v > 0 ? ".inf" : "-.inf") + "'");
  return v;
}

double given_finite_number(YamlReader& r, const std::string& key, Domain domain, const std::string& unit) {
  const double v = r.number(key, std::nullopt, domain, unit);
  if (!std::isfinite(v)) {
    r.fail(key, "expected a finite number [" + unit + "], got '" + (v > 0 ? ".inf" : "-.inf") + "'");
  }
  return v;
}

}  // namespace cartpole
