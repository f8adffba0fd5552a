// `normal: {mean, std}`: mean + std·z, z a standard normal (Box–Muller, split_mix64.h).
#include <cmath>

#include "src/campaign/distributions/builtin_distributions.h"
#include "src/core/number_format.h"

namespace cartpole {
namespace {

class NormalRecipe final : public DistributionRecipe {
 public:
  NormalRecipe(double mean, double std) : mean_(mean), std_(std) {}
  std::string draw(SplitMix64& rng) const override { return format_double(mean_ + std_ * standard_normal(rng)); }
  std::string centre() const override { return format_double(mean_); }

 private:
  double mean_, std_;
};

}  // namespace

Distribution normal_distribution() {
  return {.name = "normal",
          .description = "Gaussian of the given mean and standard deviation",
          .example = "normal: {mean: 0.1, std: 0.02}",
          .fields = {{"mean", "as key", std::nullopt, "the mean (finite)"},
                     {"std", "as key", std::nullopt, "the standard deviation (finite, > 0)"}},
          .read = [](YamlReader& axis, const std::string& name) -> std::shared_ptr<const DistributionRecipe> {
            YamlReader d = axis.mapping(name);
            const double mean = finite_number(d, "mean", Domain::any);
            const double std = finite_number(d, "std", Domain::positive);
            // A draw is mean + std·z with |z| < kMaxStandardNormal.
            if (!std::isfinite(std::abs(mean) + kMaxStandardNormal * std)) {
              d.fail("std", "a draw reaches mean ± " + format_double(kMaxStandardNormal) + " std, beyond the range "
                            "of a double (got mean " + format_double(mean) + ", std " + format_double(std) + ")");
            }
            d.finish();
            return std::make_shared<NormalRecipe>(mean, std);
          }};
}

}  // namespace cartpole
