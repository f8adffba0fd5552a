// `lognormal: {mu, sigma}`: exp(mu + sigma·z), z a standard normal: a positive value whose log is
// normal (a noise level or a friction spread over decades).
#include <cmath>

#include "src/campaign/distributions/builtin_distributions.h"
#include "src/core/number_format.h"

namespace cartpole {
namespace {

class LognormalRecipe final : public DistributionRecipe {
 public:
  LognormalRecipe(double mu, double sigma) : mu_(mu), sigma_(sigma) {}
  std::string draw(SplitMix64& rng) const override {
    return format_double(std::exp(mu_ + sigma_ * standard_normal(rng)));
  }
  std::string centre() const override { return format_double(std::exp(mu_)); }

 private:
  double mu_, sigma_;
};

}  // namespace

Distribution lognormal_distribution() {
  return {.name = "lognormal",
          .description = "positive values whose natural log is Gaussian: exp(mu + sigma·z)",
          .example = "lognormal: {mu: -8.5, sigma: 0.5}",
          .fields = {{"mu", "1", std::nullopt, "the mean of ln(value) (finite)"},
                     {"sigma", "1", std::nullopt, "the standard deviation of ln(value) (finite, > 0)"}},
          .read = [](YamlReader& axis, const std::string& name) -> std::shared_ptr<const DistributionRecipe> {
            YamlReader d = axis.mapping(name);
            const double mu = finite_number(d, "mu", Domain::any);
            const double sigma = finite_number(d, "sigma", Domain::positive);
            if (!std::isfinite(std::exp(mu + kMaxStandardNormal * sigma))) {
              d.fail("sigma", "a draw reaches exp(mu + " + format_double(kMaxStandardNormal) + " sigma), beyond the "
                              "range of a double (got mu " + format_double(mu) + ", sigma " + format_double(sigma) +
                              ")");
            }
            d.finish();
            return std::make_shared<LognormalRecipe>(mu, sigma);
          }};
}

}  // namespace cartpole
