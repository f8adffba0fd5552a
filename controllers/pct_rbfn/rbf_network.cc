#include "controllers/pct_rbfn/rbf_network.h"

#include <cmath>
#include <string>
#include <utility>

#include "src/core/demand.h"
#include "cartpole/core/error.h"

namespace cartpole {

RbfNetwork::RbfNetwork(Eigen::MatrixXd centres, double width)
    : centres_(std::move(centres)), width_(width) {
  if (centres_.rows() == 0 || centres_.cols() == 0) {
    throw Error("RbfNetwork: the centre matrix must have at least one node and one input (got " +
                std::to_string(centres_.rows()) + "x" + std::to_string(centres_.cols()) + ")");
  }
  if (!centres_.allFinite()) throw Error("RbfNetwork: centres must be finite");
  if (!(std::isfinite(width_) && width_ > 0.0)) {
    throw Error("RbfNetwork: width b must be finite and > 0 (got " + std::to_string(width_) + ")");
  }
}

Eigen::VectorXd RbfNetwork::activations(const Eigen::VectorXd& z) const {
  Eigen::VectorXd h(centres_.rows());
  activations(z, h);
  return h;
}

void RbfNetwork::activations(const Eigen::VectorXd& z, Eigen::VectorXd& h) const {
  CARTPOLE_DEMAND(z.size() == centres_.cols());
  const double two_b_squared = 2.0 * width_ * width_;
  h.resize(centres_.rows());
  for (Eigen::Index j = 0; j < centres_.rows(); ++j) {
    h[j] = std::exp(-(z.transpose() - centres_.row(j)).squaredNorm() / two_b_squared);
  }
}

}  // namespace cartpole
