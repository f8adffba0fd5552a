// `uniform: {low, high}`: low + (high - low)·u, u uniform in (0, 1).
#include <cmath>

#include "src/campaign/distributions/builtin_distributions.h"
#include "src/core/number_format.h"

namespace cartpole {
namespace {

class UniformRecipe final : public DistributionRecipe {
 public:
  UniformRecipe(double low, double high) : low_(low), high_(high) {}
  std::string draw(SplitMix64& rng) const override { return format_double(low_ + (high_ - low_) * rng.unit()); }
  std::string centre() const override { return format_double(0.5 * (low_ + high_)); }

 private:
  double low_, high_;
};

}  // namespace

Distribution uniform_distribution() {
  return {.name = "uniform",
          .description = "every value between low and high equally likely",
          .example = "uniform: {low: 0.9, high: 1.1}",
          .fields = {{"low", "as key", std::nullopt, "the least value (finite, below high)"},
                     {"high", "as key", std::nullopt, "the greatest value (finite)"}},
          .read = [](YamlReader& axis, const std::string& name) -> std::shared_ptr<const DistributionRecipe> {
            YamlReader d = axis.mapping(name);
            const double low = d.number("low", std::nullopt);
            const double high = d.number("high", std::nullopt);
            if (!(low < high) || !std::isfinite(low) || !std::isfinite(high)) {
              axis.fail(name, "expected finite low < high, got low " + format_double(low) + ", high " +
                                  format_double(high));
            }
            if (!std::isfinite(high - low)) {
              axis.fail(name, "high - low is beyond the range of a double: the draws low + (high - low)·u would be "
                              "infinite");
            }
            d.finish();
            return std::make_shared<UniformRecipe>(low, high);
          }};
}

}  // namespace cartpole
