#include "controllers/baselines/riccati.h"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <cmath>
#include <string>
#include <unsupported/Eigen/MatrixFunctions>

#include "cartpole/core/error.h"

namespace cartpole {
namespace {

// Solves Ac^T X + X Ac = -C through its Kronecker form (small n only: n^2 unknowns).
Eigen::MatrixXd solve_lyapunov(const Eigen::MatrixXd& Ac, const Eigen::MatrixXd& C) {
  const Eigen::Index n = Ac.rows();
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n * n, n * n);
  const Eigen::MatrixXd AcT = Ac.transpose();
  // vec(Ac^T X) = (I kron Ac^T) vec X, vec(X Ac) = (Ac^T kron I) vec X (column-major vec).
  for (Eigen::Index i = 0; i < n; ++i) {
    K.block(i * n, i * n, n, n) += AcT;
    for (Eigen::Index j = 0; j < n; ++j) {
      K.block(i * n, j * n, n, n) += AcT(i, j) * Eigen::MatrixXd::Identity(n, n);
    }
  }
  const Eigen::VectorXd rhs = -Eigen::Map<const Eigen::VectorXd>(C.data(), n * n);
  const Eigen::VectorXd x = K.partialPivLu().solve(rhs);
  const Eigen::MatrixXd X = Eigen::Map<const Eigen::MatrixXd>(x.data(), n, n);
  return 0.5 * (X + X.transpose());
}

}  // namespace

double continuous_riccati_relative_residual(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                            const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R,
                                            const Eigen::MatrixXd& P) {
  const Eigen::MatrixXd AtP = A.transpose() * P, PA = P * A;
  const Eigen::MatrixXd PGP = P * B * R.inverse() * B.transpose() * P;
  const double scale = AtP.norm() + PA.norm() + PGP.norm() + Q.norm();
  return (AtP + PA - PGP + Q).norm() / scale;
}

double discrete_riccati_relative_residual(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                          const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R,
                                          const Eigen::MatrixXd& P) {
  const Eigen::MatrixXd AtPA = A.transpose() * P * A;
  const Eigen::MatrixXd AtPB = A.transpose() * P * B;
  const Eigen::MatrixXd gain_term = AtPB * (R + B.transpose() * P * B).inverse() * AtPB.transpose();
  const double scale = AtPA.norm() + P.norm() + gain_term.norm() + Q.norm();
  return (AtPA - P - gain_term + Q).norm() / scale;
}

Eigen::MatrixXd solve_continuous_riccati(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                         const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R) {
  const Eigen::Index n = A.rows();
  const Eigen::MatrixXd G = B * R.inverse() * B.transpose();
  Eigen::MatrixXd H(2 * n, 2 * n);
  H << A, -G, -Q, -A.transpose();
  const Eigen::ComplexEigenSolver<Eigen::MatrixXd> eigen(H);
  if (eigen.info() != Eigen::Success) throw Error("CARE: the Hamiltonian eigenproblem failed");

  // The stable invariant subspace [U1; U2] gives P = U2 U1^-1.
  Eigen::MatrixXcd U(2 * n, n);
  Eigen::Index stable = 0;
  for (Eigen::Index k = 0; k < 2 * n; ++k) {
    const double re = eigen.eigenvalues()[k].real();
    if (std::abs(re) < 1e-12 * (1.0 + std::abs(eigen.eigenvalues()[k]))) {
      throw Error("CARE: the Hamiltonian has an eigenvalue on the imaginary axis (no stabilizing "
                  "solution: check that (A, B) is stabilizable and Q, R are valid)");
    }
    if (re < 0.0 && stable < n) U.col(stable++) = eigen.eigenvectors().col(k);
  }
  if (stable != n) throw Error("CARE: expected " + std::to_string(n) + " stable Hamiltonian eigenvalues");
  // P = U2 U1^-1, i.e. U1^T P^T = U2^T.
  const Eigen::MatrixXcd U1 = U.topRows(n), U2 = U.bottomRows(n);
  const Eigen::MatrixXcd Pc = U1.transpose().partialPivLu().solve(U2.transpose()).transpose();
  Eigen::MatrixXd P = 0.5 * (Pc.real() + Pc.real().transpose());

  // Newton-Kleinman: with K = R^-1 B^T P, solve (A - B K)^T X + X (A - B K) = -(Q + K^T R K).
  // Each step polishes the eigenvector solution to working precision.
  double residual = continuous_riccati_relative_residual(A, B, Q, R, P);
  for (int step = 0; step < 20 && residual > 0.0; ++step) {
    const Eigen::MatrixXd K = R.inverse() * B.transpose() * P;
    const Eigen::MatrixXd X = solve_lyapunov(A - B * K, Q + K.transpose() * R * K);
    const double next = continuous_riccati_relative_residual(A, B, Q, R, X);
    if (!(next < residual)) break;
    P = X;
    residual = next;
  }
  if (!P.allFinite()) throw Error("CARE: the solution is not finite (is (A, B) stabilizable?)");
  const Eigen::MatrixXd closed_loop = A - B * (R.inverse() * B.transpose() * P);
  const double abscissa = Eigen::EigenSolver<Eigen::MatrixXd>(closed_loop).eigenvalues().real().maxCoeff();
  if (!(abscissa < 0.0)) {
    throw Error("CARE: the solution does not stabilize A - B K (largest real part " +
                std::to_string(abscissa) + "; is (A, B) stabilizable?)");
  }
  return P;
}

Eigen::MatrixXd solve_discrete_riccati(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                       const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R) {
  const Eigen::Index n = A.rows();
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(n, n);
  Eigen::MatrixXd Ak = A, Gk = B * R.inverse() * B.transpose(), Hk = Q;
  for (int step = 0; step < 100; ++step) {
    const Eigen::PartialPivLU<Eigen::MatrixXd> W(I + Gk * Hk);
    const Eigen::MatrixXd W_A = W.solve(Ak);   // (I + G H)^-1 A
    const Eigen::MatrixXd W_G = W.solve(Gk);   // (I + G H)^-1 G
    const Eigen::MatrixXd H_next = Hk + Ak.transpose() * Hk * W_A;
    Gk = Gk + Ak * W_G * Ak.transpose();
    Ak = Ak * W_A;
    const double change = (H_next - Hk).norm();
    Hk = 0.5 * (H_next + H_next.transpose());
    if (!Hk.allFinite()) break;
    if (change <= 1e-13 * Hk.norm()) {
      const Eigen::MatrixXd K = (R + B.transpose() * Hk * B).inverse() * B.transpose() * Hk * A;
      const double radius = Eigen::EigenSolver<Eigen::MatrixXd>(A - B * K).eigenvalues().cwiseAbs().maxCoeff();
      if (radius < 1.0) return Hk;
      throw Error("DARE: the solution does not stabilize A - B K (spectral radius " + std::to_string(radius) +
                  "; is (A, B) stabilizable?)");
    }
  }
  throw Error("DARE: the doubling iteration did not converge (no stabilizing solution: check that "
              "(A, B) is stabilizable and Q, R are valid)");
}

void discretize_zero_order_hold(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, double dt,
                                Eigen::MatrixXd& Ad, Eigen::MatrixXd& Bd) {
  const Eigen::Index n = A.rows(), m = B.cols();
  Eigen::MatrixXd augmented = Eigen::MatrixXd::Zero(n + m, n + m);
  augmented.topLeftCorner(n, n) = A * dt;
  augmented.topRightCorner(n, m) = B * dt;
  const Eigen::MatrixXd exponential = augmented.exp();
  Ad = exponential.topLeftCorner(n, n);
  Bd = exponential.topRightCorner(n, m);
}

}  // namespace cartpole
