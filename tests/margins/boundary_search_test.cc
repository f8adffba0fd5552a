#include "src/margins/boundary_search.h"

#include <gtest/gtest.h>

#include <cmath>

#include "cartpole/core/error.h"

namespace cartpole {
namespace {

// A stand-in for runs: passes below (or above) a known boundary, counting its calls.
struct Threshold {
  double boundary;
  bool passes_below = true;
  int calls = 0;
  ProbeBatch batch() {
    return [this](const std::vector<double>& values) {
      std::vector<ProbeOutcome> out;
      for (const double v : values) {
        ++calls;
        const bool pass = passes_below ? v < boundary : v > boundary;
        out.push_back({pass, pass ? "completed" : "fell at 1 s", calls});
      }
      return out;
    };
  }
};

TEST(BoundarySearch, FindsAKnownBoundaryToOnePercentOfTheBracketInTenRuns) {
  Threshold t{0.3712};
  BoundarySearchSettings s;
  s.tolerance = 0.01;
  const BoundaryResult r = search_boundary(s, t.batch());
  ASSERT_EQ(r.outcome, BoundaryOutcome::found) << r.message;
  EXPECT_TRUE(r.low_passes);
  EXPECT_LT(r.pass_value, 0.3712);
  EXPECT_GE(r.fail_value, 0.3712);
  EXPECT_LE(r.fail_value - r.pass_value, 0.01);
  EXPECT_NEAR(r.boundary(), 0.3712, 0.005);
  EXPECT_LE(t.calls, 10);
  EXPECT_EQ(r.probes.size(), static_cast<size_t>(t.calls));
}

TEST(BoundarySearch, FindsTheDirectionFromTheEnds) {
  Threshold t{2.5, false};
  BoundarySearchSettings s;
  s.lower = 1.0;
  s.upper = 5.0;
  s.tolerance = 0.04;
  const BoundaryResult r = search_boundary(s, t.batch());
  ASSERT_EQ(r.outcome, BoundaryOutcome::found);
  EXPECT_FALSE(r.low_passes);
  EXPECT_GT(r.pass_value, 2.5);
  EXPECT_LE(r.fail_value, 2.5);
  EXPECT_NEAR(r.boundary(), 2.5, 0.02);
}

TEST(BoundarySearch, RefusesABracketWhoseEndsBothPassOrBothFailWithTheirResults) {
  Threshold t{10.0};
  const BoundaryResult pass = search_boundary(BoundarySearchSettings{}, t.batch());
  EXPECT_EQ(pass.outcome, BoundaryOutcome::both_pass);
  EXPECT_EQ(pass.message, "both ends pass (0: completed; 1: completed): the bracket does not bracket a boundary");
  Threshold f{-1.0};
  const BoundaryResult fail = search_boundary(BoundarySearchSettings{}, f.batch());
  EXPECT_EQ(fail.outcome, BoundaryOutcome::both_fail);
  EXPECT_NE(fail.message.find("both ends fail (0: fell at 1 s; 1: fell at 1 s)"), std::string::npos) << fail.message;
}

TEST(BoundarySearch, ReportsABracketThatIsNotMonotoneInsteadOfBisectingIt) {
  // pass, fail, pass, fail along the pre-scan: a failing band around 0.25 and another above 0.9.
  const ProbeBatch batch = [](const std::vector<double>& values) {
    std::vector<ProbeOutcome> out;
    for (const double v : values) {
      const bool pass = !(std::abs(v - 0.25) < 0.05 || v > 0.9);
      out.push_back({pass, pass ? "completed" : "fell", -1});
    }
    return out;
  };
  const BoundaryResult r = search_boundary(BoundarySearchSettings{}, batch);
  EXPECT_EQ(r.outcome, BoundaryOutcome::not_monotone);
  EXPECT_EQ(r.message,
            "not monotone: pass and fail alternate along the pre-scan (0: pass (completed); 0.25: fail (fell); 0.5: pass "
            "(completed); 0.75: pass (completed); 1: fail (fell))");
}

TEST(BoundarySearch, SnapsToTheQuantumAndStopsWhenNothingIsLeftBetween) {
  Threshold t{0.0375};
  BoundarySearchSettings s;
  s.upper = 0.1;
  s.tolerance = 1e-6;  // finer than the quantum: the quantum decides
  s.quantum = 0.001;
  const BoundaryResult r = search_boundary(s, t.batch());
  ASSERT_EQ(r.outcome, BoundaryOutcome::found);
  EXPECT_NEAR(r.pass_value, 0.037, 1e-12);
  EXPECT_NEAR(r.fail_value, 0.038, 1e-12);
  for (const Probe& p : r.probes) EXPECT_NEAR(p.value / 0.001, std::round(p.value / 0.001), 1e-9) << p.value;
}

TEST(BoundarySearch, ParallelRoundsCutTheBracketIntoMoreParts) {
  Threshold t{0.6180};
  BoundarySearchSettings s;
  s.tolerance = 0.001;
  s.parallel = 3;
  std::vector<size_t> batch_sizes;
  const ProbeBatch inner = t.batch();
  const BoundaryResult r = search_boundary(s, [&](const std::vector<double>& v) {
    batch_sizes.push_back(v.size());
    return inner(v);
  });
  ASSERT_EQ(r.outcome, BoundaryOutcome::found);
  EXPECT_NEAR(r.boundary(), 0.618, 0.0005);
  EXPECT_EQ(batch_sizes.front(), 5u);
  for (size_t i = 1; i < batch_sizes.size(); ++i) EXPECT_EQ(batch_sizes[i], 3u);
  EXPECT_LE(batch_sizes.size(), 6u);  // 0.25 / 4^k <= 0.001 after 4 rounds
}

TEST(BoundarySearch, RefusesSettingsOutOfRange) {
  Threshold t{0.5};
  BoundarySearchSettings s;
  s.lower = 1.0;
  s.upper = 1.0;
  EXPECT_THROW(search_boundary(s, t.batch()), Error);
  s = BoundarySearchSettings{};
  s.tolerance = 0.0;
  EXPECT_THROW(search_boundary(s, t.batch()), Error);
  s = BoundarySearchSettings{};
  s.prescan_points = 1;
  EXPECT_THROW(search_boundary(s, t.batch()), Error);
  EXPECT_EQ(t.calls, 0);
}

}  // namespace
}  // namespace cartpole
