// Algebraic Riccati equations for the LQR baseline.
//   Continuous (CARE): A^T P + P A - P B R^-1 B^T P + Q = 0
//   Discrete   (DARE): A^T P A - P - A^T P B (R + B^T P B)^-1 B^T P A + Q = 0
// Both return the stabilizing solution and throw cartpole::Error when there is none (e.g. an
// unstabilizable pair or eigenvalues on the stability boundary).
#pragma once

#include <Eigen/Core>

namespace cartpole {

// Eigenvectors of the Hamiltonian for its stable eigenvalues, then Newton-Kleinman refinement
// (each step a Lyapunov equation) until the residual stops decreasing.
Eigen::MatrixXd solve_continuous_riccati(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                         const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R);
// Structure-preserving doubling algorithm (quadratically convergent).
Eigen::MatrixXd solve_discrete_riccati(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                       const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R);

// ||residual||_F divided by the sum of the Frobenius norms of the equation's terms.
double continuous_riccati_relative_residual(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                            const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R,
                                            const Eigen::MatrixXd& P);
double discrete_riccati_relative_residual(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                          const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R,
                                          const Eigen::MatrixXd& P);

// Zero-order-hold discretization at period dt: exp([A B; 0 0] dt) = [Ad Bd; 0 I].
void discretize_zero_order_hold(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, double dt,
                                Eigen::MatrixXd& Ad, Eigen::MatrixXd& Bd);

}  // namespace cartpole
