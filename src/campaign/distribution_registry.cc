#include "src/campaign/distribution_registry.h"

#include <algorithm>
#include <cmath>

namespace cartpole {

const std::vector<std::string>& axis_grid_kinds() {
  static const std::vector<std::string> kinds = {"values", "linspace", "logspace"};
  return kinds;
}

void DistributionRegistry::add(Distribution distribution) {
  const std::vector<std::string>& grid = axis_grid_kinds();
  if (distribution.name == "key" || distribution.name == kSearchAxisKind ||
      std::find(grid.begin(), grid.end(), distribution.name) != grid.end()) {
    throw Error("campaign distribution registry: '" + distribution.name + "' is a key of every campaign axis (key, " +
                join(grid) + ", " + kSearchAxisKind + "), not a name a distribution can take");
  }
  Registry<Distribution>::add(std::move(distribution));
}

double finite_number(YamlReader& r, const std::string& key, Domain domain) {
  const double v = r.number(key, std::nullopt, domain);
  if (!std::isfinite(v)) {
    r.fail(key, std::string("expected a finite ") + (domain == Domain::positive ? "positive number" : "number") +
                    ", got '" + (v > 0 ? ".inf" : "-.inf") + "'");
  }
  return v;
}

YAML::Node value_list(YamlReader& axis, const std::string& key) {
  const YAML::Node list = axis.raw(key);
  if (!list.IsSequence() || list.size() == 0) {
    axis.fail(key, "expected a non-empty list of values, got " +
                       (list.IsSequence() ? std::string("an empty list") : describe_yaml(list)));
  }
  if (list.size() > static_cast<size_t>(kMaxAxisValues)) axis.fail(key, "more than 1000000 values");
  return list;
}

std::string yaml_flow_text(const YAML::Node& node) {
  YAML::Emitter out;
  out << YAML::Flow << node;
  return out.c_str();
}

}  // namespace cartpole
