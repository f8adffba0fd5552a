// The distributions a campaign axis can draw from (`vary[i].<name>`), one registry entry each. An
// entry carries its name, a one-line description, an example of how an axis writes it, the table
// of its fields and a read function that validates them into a DistributionRecipe when the
// campaign is loaded. The recipe draws each run's value (src/campaign/run_plan.cc) and names a
// representative value the campaign checks the base scenario with (src/campaign/campaign_inputs.cc).
// A new distribution is one file (src/campaign/distributions/) and one registration
// (builtin_distributions.cc); `cartpole list distributions` prints the entries.
#pragma once

#include <yaml-cpp/yaml.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "cartpole/core/parameters.h"
#include "cartpole/core/registry.h"
#include "src/campaign/split_mix64.h"
#include "src/config/yaml_reader.h"

namespace cartpole {

class DistributionRecipe {
 public:
  virtual ~DistributionRecipe() = default;
  // One run's value, as YAML text (format_double() for a number). The rng calls a draw makes, and
  // their order, are part of every campaign's plan: a change moves the draws of existing campaigns.
  virtual std::string draw(SplitMix64& rng) const = 0;
  // A value the distribution stands for (its centre; a listed one for choice): the campaign loads
  // the base scenario with it to check that the key takes the distribution's values.
  virtual std::string centre() const = 0;
  // Every value it draws from, when it lists them (choice): each one that may name a file is
  // loaded with the base scenario when the campaign loads. Empty for a distribution of numbers.
  virtual const std::vector<std::string>& listed_values() const {
    static const std::vector<std::string> none;
    return none;
  }
};

struct Distribution {
  std::string name;
  std::string description;
  std::string example;  // how an axis writes it: "uniform: {low: 0.9, high: 1.1}"
  // The keys of its mapping; empty for one written as a list (choice).
  std::vector<FieldInfo> fields;
  // Reads `axis.<name>` (the reader of the axis's mapping and the distribution's name, its key
  // there) into a recipe, or throws cartpole::Error at the line of the value or of a field. Reads
  // record their resolved values (the resolved campaign, and so its digest, is made of them).
  std::function<std::shared_ptr<const DistributionRecipe>(YamlReader& axis, const std::string& name)> read;
};

// Registry<Distribution> that also refuses the names of an axis's other keys (`key`, the grid
// kinds and `search`): an axis names its kind by its key, so one of those would be ambiguous.
class DistributionRegistry : public Registry<Distribution> {
 public:
  using Registry<Distribution>::Registry;
  void add(Distribution distribution);
};

// The process-wide registry with the built-in distributions (src/campaign/distributions/).
// Register before any campaign is loaded; not synchronized.
DistributionRegistry& distribution_registry();

// The keys of an axis mapping besides the distributions' names, in the order messages list them.
const std::vector<std::string>& axis_grid_kinds();  // values, linspace, logspace
inline const std::string kSearchAxisKind = "search";

// Helpers for the distributions' readers.
// A number that must be finite (YAML's .inf reads as a number, and Domain::positive admits it).
double finite_number(YamlReader& r, const std::string& key, Domain domain);
// At most this many listed values in an axis (grid values, choices).
inline constexpr long long kMaxAxisValues = 1'000'000;
// `axis.<key>` as a non-empty list of at most kMaxAxisValues values, or an error at its line.
YAML::Node value_list(YamlReader& axis, const std::string& key);
// A value as one line of YAML text (flow style): how axes keep their listed values.
std::string yaml_flow_text(const YAML::Node& node);

}  // namespace cartpole
