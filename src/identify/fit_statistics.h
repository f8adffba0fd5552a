// What the data say about the fitted parameters, from the Jacobian of the weighted residuals at
// the optimum: the segments' initial states are eliminated (Schur complement, exact: each state
// enters its own segment's residuals only), leaving the p×p information matrix H of the physical
// parameters; with the residual variance s² = rᵀr / (n − unknowns), the covariance is s²·H⁻¹.
// H's columns are scaled to unit diagonal first; its eigenvalues are the squared singular values
// of the scaled Jacobian (reduced). A direction whose singular value is below kNullSpaceRatio of
// the largest is one the data cannot see: the covariance is the pseudo-inverse on the rest.
// Whether a parameter (or a combination, e.g. M + m) is determined: its variance is computed twice,
// once over the seen directions and once over the unseen ones as if they were seen just at the
// threshold; it is NOT determined when the unseen part would exceed the seen one. Rounding in
// the Jacobian leaves a determined combination a component of ~1e-6 along an unseen direction,
// which this ignores; a real one is orders of magnitude above.
#pragma once

#include <ceres/crs_matrix.h>

#include <Eigen/Core>
#include <string>
#include <vector>

namespace cartpole::identify {

inline constexpr double kNullSpaceRatio = 1e-5;

struct InformationMatrix {
  Eigen::MatrixXd H;      // p×p, reduced, in the fit's variables
  double residual_sum_of_squares = 0.0;
  size_t residuals = 0;
  size_t unknowns = 0;    // p + 4 per segment
};

// `state_blocks`: per segment, its rows (first row, count) and its 4 columns (after the p
// parameter columns, in segment order).
InformationMatrix reduced_information(const ceres::CRSMatrix& jacobian, const std::vector<double>& residuals, size_t p,
                                      const std::vector<std::pair<size_t, size_t>>& segment_rows);

struct FitStatistics {
  double residual_variance = 0.0;        // s², of the weighted residuals (≈ 1 when the weights are right)
  Eigen::MatrixXd covariance;            // of the fit's variables (pseudo-inverse when rank deficient)
  Eigen::VectorXd singular_values;       // of the scaled reduced Jacobian, largest first
  Eigen::MatrixXd null_directions;       // columns, in the scaled variables
  std::vector<bool> identifiable;        // per variable
  std::vector<double> unseen_variance_ratio;  // per variable: unseen / seen part of its variance
  // The variables' scaling D (H's diagonal, square-rooted): the eigenvectors are in D·u.
  Eigen::VectorXd column_scale;
  Eigen::VectorXd eigenvalues;   // of the scaled H, ascending
  Eigen::MatrixXd eigenvectors;  // columns
  std::vector<bool> unseen;      // per eigenvalue
};

FitStatistics fit_statistics(const InformationMatrix& information);

// For a linear combination of the variables with gradient g: whether the data determine it, and
// its variance (gᵀ C g).
struct CombinationStatistics {
  bool determined = false;
  double variance = 0.0;
  double unseen_variance_ratio = 0.0;
};
CombinationStatistics combination_statistics(const FitStatistics& statistics, const Eigen::VectorXd& gradient);

}  // namespace cartpole::identify
