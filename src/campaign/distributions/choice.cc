// `choice: [a, b, ...]`: one of the listed values (scalars or mappings), each equally likely.
#include "src/campaign/distributions/builtin_distributions.h"

namespace cartpole {
namespace {

class ChoiceRecipe final : public DistributionRecipe {
 public:
  explicit ChoiceRecipe(std::vector<std::string> values) : values_(std::move(values)) {}
  std::string draw(SplitMix64& rng) const override {
    const auto n = static_cast<std::uint64_t>(values_.size());
    return values_[static_cast<size_t>(rng.next() % n)];  // bias < n / 2^64
  }
  std::string centre() const override { return values_.front(); }
  const std::vector<std::string>& listed_values() const override { return values_; }

 private:
  std::vector<std::string> values_;
};

}  // namespace

Distribution choice_distribution() {
  return {.name = "choice",
          .description = "one of the listed values (numbers, names or mappings), each equally likely",
          .example = "choice: [lqr, pd]",
          .fields = {},
          .read = [](YamlReader& axis, const std::string& name) -> std::shared_ptr<const DistributionRecipe> {
            const YAML::Node list = value_list(axis, name);
            std::vector<std::string> values;
            for (const YAML::Node& value : list) values.push_back(yaml_flow_text(value));
            axis.set_resolved(name, list);
            return std::make_shared<ChoiceRecipe>(std::move(values));
          }};
}

}  // namespace cartpole
