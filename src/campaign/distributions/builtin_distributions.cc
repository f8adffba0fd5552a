// The distributions cartpole ships. Adding one: a file defining `Distribution <name>_distribution()`
// and one line here (with its declaration in builtin_distributions.h).
#include "src/campaign/distributions/builtin_distributions.h"

namespace cartpole {

DistributionRegistry& distribution_registry() {
  static DistributionRegistry registry = [] {
    DistributionRegistry r("campaign distribution");
    r.add(uniform_distribution());
    r.add(normal_distribution());
    r.add(lognormal_distribution());
    r.add(choice_distribution());
    return r;
  }();
  return registry;
}

}  // namespace cartpole
