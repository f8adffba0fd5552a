#include "src/identify/fit_statistics.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>

namespace cartpole::identify {

InformationMatrix reduced_information(const ceres::CRSMatrix& jacobian, const std::vector<double>& residuals, size_t p,
                                      const std::vector<std::pair<size_t, size_t>>& segment_rows) {
  InformationMatrix info;
  info.H = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(p), static_cast<Eigen::Index>(p));
  const Eigen::Index P = static_cast<Eigen::Index>(p);
  for (size_t s = 0; s < segment_rows.size(); ++s) {
    const auto [first_row, rows] = segment_rows[s];
    Eigen::MatrixXd Jp = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(rows), P);
    Eigen::MatrixXd Js = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(rows), 4);
    const int state_column = static_cast<int>(p + 4 * s);
    for (size_t r = 0; r < rows; ++r) {
      const size_t row = first_row + r;
      for (int k = jacobian.rows[row]; k < jacobian.rows[row + 1]; ++k) {
        const int c = jacobian.cols[static_cast<size_t>(k)];
        const double v = jacobian.values[static_cast<size_t>(k)];
        if (c < static_cast<int>(p)) {
          Jp(static_cast<Eigen::Index>(r), c) = v;
        } else if (c >= state_column && c < state_column + 4) {
          Js(static_cast<Eigen::Index>(r), c - state_column) = v;
        }
      }
    }
    // Jpᵀ(I − Js (JsᵀJs)⁻¹ Jsᵀ)Jp: what the parameters explain beyond a fresh initial state.
    const Eigen::MatrixXd JsTJp = Js.transpose() * Jp;
    const Eigen::Matrix4d JsTJs = Js.transpose() * Js;
    info.H += Jp.transpose() * Jp - JsTJp.transpose() * JsTJs.completeOrthogonalDecomposition().solve(JsTJp);
  }
  for (double r : residuals) info.residual_sum_of_squares += r * r;
  info.residuals = residuals.size();
  info.unknowns = p + 4 * segment_rows.size();
  return info;
}

namespace {

// The unseen and seen parts of the variance of a combination with gradient g_w in the scaled
// variables, as a ratio (infinite when nothing of it is seen).
double unseen_ratio(const FitStatistics& st, const Eigen::VectorXd& g_scaled) {
  const double threshold = kNullSpaceRatio * kNullSpaceRatio * st.eigenvalues.maxCoeff();
  double seen = 0.0, unseen = 0.0;
  for (Eigen::Index i = 0; i < st.eigenvalues.size(); ++i) {
    const double projection = st.eigenvectors.col(i).dot(g_scaled);
    if (st.unseen[static_cast<size_t>(i)]) {
      unseen += projection * projection / threshold;
    } else {
      seen += projection * projection / st.eigenvalues[i];
    }
  }
  return seen > 0.0 ? unseen / seen : (unseen > 0.0 ? INFINITY : 0.0);
}

}  // namespace

FitStatistics fit_statistics(const InformationMatrix& information) {
  FitStatistics st;
  const Eigen::MatrixXd& H = information.H;
  const Eigen::Index p = H.rows();
  const double dof = static_cast<double>(information.residuals) - static_cast<double>(information.unknowns);
  st.residual_variance = dof > 0.0 ? information.residual_sum_of_squares / dof : NAN;
  st.column_scale = H.diagonal().cwiseMax(0.0).cwiseSqrt();
  Eigen::VectorXd inverse_scale(p);
  for (Eigen::Index i = 0; i < p; ++i) inverse_scale[i] = st.column_scale[i] > 0.0 ? 1.0 / st.column_scale[i] : 0.0;
  const Eigen::MatrixXd scaled = inverse_scale.asDiagonal() * H * inverse_scale.asDiagonal();
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(0.5 * (scaled + scaled.transpose()));
  st.eigenvalues = eigen.eigenvalues().cwiseMax(0.0);  // ascending
  st.eigenvectors = eigen.eigenvectors();
  st.singular_values = st.eigenvalues.reverse().cwiseSqrt();
  const double largest = p > 0 ? st.singular_values[0] : 0.0;
  Eigen::MatrixXd pseudo_inverse = Eigen::MatrixXd::Zero(p, p);
  std::vector<Eigen::Index> null;
  for (Eigen::Index i = 0; i < p; ++i) {
    const double sigma = std::sqrt(st.eigenvalues[i]);
    const bool unseen = sigma <= kNullSpaceRatio * largest || sigma == 0.0;
    st.unseen.push_back(unseen);
    if (unseen) {
      null.push_back(i);
    } else {
      pseudo_inverse += st.eigenvectors.col(i) * st.eigenvectors.col(i).transpose() / st.eigenvalues[i];
    }
  }
  st.null_directions.resize(p, static_cast<Eigen::Index>(null.size()));
  for (size_t k = 0; k < null.size(); ++k) st.null_directions.col(static_cast<Eigen::Index>(k)) = st.eigenvectors.col(null[k]);
  st.covariance = st.residual_variance * inverse_scale.asDiagonal() * pseudo_inverse * inverse_scale.asDiagonal();
  for (Eigen::Index i = 0; i < p; ++i) {
    const double ratio = st.column_scale[i] > 0.0 ? unseen_ratio(st, Eigen::VectorXd::Unit(p, i)) : INFINITY;
    st.unseen_variance_ratio.push_back(ratio);
    st.identifiable.push_back(ratio <= 1.0);
  }
  return st;
}

CombinationStatistics combination_statistics(const FitStatistics& st, const Eigen::VectorXd& gradient) {
  CombinationStatistics c;
  // In the scaled variables w = D·u the gradient is D⁻¹·g.
  Eigen::VectorXd g_scaled(gradient.size());
  for (Eigen::Index i = 0; i < gradient.size(); ++i) {
    if (st.column_scale[i] == 0.0 && gradient[i] != 0.0) return c;  // a variable the data do not touch
    g_scaled[i] = st.column_scale[i] > 0.0 ? gradient[i] / st.column_scale[i] : 0.0;
  }
  c.unseen_variance_ratio = unseen_ratio(st, g_scaled);
  c.determined = g_scaled.norm() > 0.0 && c.unseen_variance_ratio <= 1.0;
  c.variance = gradient.dot(st.covariance * gradient);
  return c;
}

}  // namespace cartpole::identify
