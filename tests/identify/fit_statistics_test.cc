#include "src/identify/fit_statistics.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

namespace cartpole::identify {
namespace {

// A dense Jacobian as Ceres' CRSMatrix.
ceres::CRSMatrix crs(const Eigen::MatrixXd& J) {
  ceres::CRSMatrix m;
  m.num_rows = static_cast<int>(J.rows());
  m.num_cols = static_cast<int>(J.cols());
  m.rows.push_back(0);
  for (Eigen::Index r = 0; r < J.rows(); ++r) {
    for (Eigen::Index c = 0; c < J.cols(); ++c) {
      if (J(r, c) == 0.0) continue;
      m.cols.push_back(static_cast<int>(c));
      m.values.push_back(J(r, c));
    }
    m.rows.push_back(static_cast<int>(m.cols.size()));
  }
  return m;
}

// p parameter columns, then 4 state columns per segment, each segment's rows depending on its
// own state only: the layout of the shooting problem.
Eigen::MatrixXd shooting_jacobian(const Eigen::MatrixXd& parameter_columns, size_t segments, size_t rows_per_segment,
                                  std::mt19937& rng) {
  std::normal_distribution<double> normal;
  const Eigen::Index p = parameter_columns.cols();
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(parameter_columns.rows(), p + static_cast<Eigen::Index>(4 * segments));
  J.leftCols(p) = parameter_columns;
  for (size_t s = 0; s < segments; ++s) {
    for (size_t r = 0; r < rows_per_segment; ++r) {
      for (int c = 0; c < 4; ++c) J(static_cast<Eigen::Index>(s * rows_per_segment + r), p + static_cast<Eigen::Index>(4 * s) + c) = normal(rng);
    }
  }
  return J;
}

TEST(FitStatistics, ReducedInformationIsTheMarginalOfTheFullProblem) {
  std::mt19937 rng(3);
  std::normal_distribution<double> normal;
  const size_t segments = 3, rows = 20, p = 2;
  Eigen::MatrixXd Jp(static_cast<Eigen::Index>(segments * rows), static_cast<Eigen::Index>(p));
  for (Eigen::Index i = 0; i < Jp.size(); ++i) Jp.data()[i] = normal(rng);
  const Eigen::MatrixXd J = shooting_jacobian(Jp, segments, rows, rng);
  std::vector<double> residuals(static_cast<size_t>(J.rows()));
  for (double& r : residuals) r = 0.5 * normal(rng);
  std::vector<std::pair<size_t, size_t>> blocks;
  for (size_t s = 0; s < segments; ++s) blocks.emplace_back(s * rows, rows);
  const InformationMatrix info = reduced_information(crs(J), residuals, p, blocks);
  const FitStatistics st = fit_statistics(info);
  // The parameters' block of s²·(JᵀJ)⁻¹ of the whole problem, states included.
  const Eigen::MatrixXd full = (J.transpose() * J).inverse();
  double rss = 0.0;
  for (double r : residuals) rss += r * r;
  const double s2 = rss / static_cast<double>(J.rows() - J.cols());
  EXPECT_NEAR(st.residual_variance, s2, 1e-12);
  for (Eigen::Index a = 0; a < 2; ++a) {
    for (Eigen::Index b = 0; b < 2; ++b) EXPECT_NEAR(st.covariance(a, b), s2 * full(a, b), 1e-12 * std::abs(s2 * full(a, a)));
  }
  EXPECT_TRUE(st.identifiable[0]);
  EXPECT_TRUE(st.identifiable[1]);
  EXPECT_EQ(st.null_directions.cols(), 0);
}

// Two parameters that enter only through their sum (like M and m through M + m): neither is
// identifiable, the sum is determined, the difference is not.
TEST(FitStatistics, ParametersSeenOnlyThroughTheirSumAreNotIdentifiable) {
  std::mt19937 rng(5);
  std::normal_distribution<double> normal;
  const size_t segments = 2, rows = 30;
  Eigen::MatrixXd Jp(static_cast<Eigen::Index>(segments * rows), 3);
  for (Eigen::Index r = 0; r < Jp.rows(); ++r) {
    const double through_sum = normal(rng);
    Jp(r, 0) = through_sum;
    Jp(r, 1) = 2.0 * through_sum;  // the second variable's unit is half the first's
    Jp(r, 2) = normal(rng);
  }
  const Eigen::MatrixXd J = shooting_jacobian(Jp, segments, rows, rng);
  std::vector<double> residuals(static_cast<size_t>(J.rows()), 0.01);
  const FitStatistics st = fit_statistics(reduced_information(crs(J), residuals, 3, {{0, rows}, {rows, rows}}));
  EXPECT_FALSE(st.identifiable[0]);
  EXPECT_FALSE(st.identifiable[1]);
  EXPECT_TRUE(st.identifiable[2]);
  EXPECT_EQ(st.null_directions.cols(), 1);
  EXPECT_LT(st.singular_values[2], 1e-8 * st.singular_values[0]);
  EXPECT_TRUE(combination_statistics(st, Eigen::Vector3d(1.0, 2.0, 0.0)).determined);  // u0 + 2 u1
  EXPECT_FALSE(combination_statistics(st, Eigen::Vector3d(1.0, -2.0, 0.0)).determined);
  EXPECT_TRUE(combination_statistics(st, Eigen::Vector3d(0.0, 0.0, 1.0)).determined);
}

}  // namespace
}  // namespace cartpole::identify
