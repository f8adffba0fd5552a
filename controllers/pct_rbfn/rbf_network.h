// Gaussian radial basis functions, eq. (1) of the paper with its missing minus sign restored
// (controller.md): h_j(z) = exp(-||z - c_j||^2 / (2 b^2)), one width b for every node.
// The network only evaluates h(z); the weights (P_hat, T_hat) belong to the controller, which
// forms f_hat = P_hat^T h and g_hat = T_hat^T h.
#pragma once

#include <Eigen/Core>

namespace cartpole {

class RbfNetwork {
 public:
  // centres: one row per node c_j, one column per input. width: b > 0.
  // Throws cartpole::Error for an empty centre matrix, non-finite centres or b <= 0.
  RbfNetwork(Eigen::MatrixXd centres, double width);

  int node_count() const { return static_cast<int>(centres_.rows()); }
  int input_count() const { return static_cast<int>(centres_.cols()); }
  const Eigen::MatrixXd& centres() const { return centres_; }
  double width() const { return width_; }

  // h(z), eq. (1). z must have input_count() entries.
  Eigen::VectorXd activations(const Eigen::VectorXd& z) const;
  // The same into h, resized to node_count(): no allocation when it has that size already (the
  // controller calls this every control period).
  void activations(const Eigen::VectorXd& z, Eigen::VectorXd& h) const;

 private:
  Eigen::MatrixXd centres_;
  double width_;
};

}  // namespace cartpole
