#include "src/identify/identification_report.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "cartpole/model/urdf_loader.h"
#include "src/identify/identification_outputs.h"
#include "tests/support/temp_files.h"

namespace cartpole::identify {
namespace {

size_t count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// A result as identify() leaves it: cart mass and damping measured (correlated), pole mass fixed,
// pole COM not identifiable, one experiment of 3000 samples.
IdentificationResult hand_made_result() {
  IdentificationResult r;
  r.model_path = "models/cartpole.urdf";
  r.model = load_model(r.model_path);
  const ParameterValues model = model_parameter_values(r.model);
  for (const ParameterInfo& pi : parameter_table()) r.parameters.push_back({pi.key, at(model, pi.key), at(model, pi.key)});
  const auto set = [&](ParameterKey key, double value, ParameterResult::Role role, double se, bool identifiable) {
    ParameterResult& p = r.parameters[static_cast<size_t>(key)];
    p.value = value, p.role = role, p.standard_error = se, p.identifiable = identifiable;
  };
  set(ParameterKey::cart_mass, 0.7, ParameterResult::Role::fitted, 0.01, true);
  set(ParameterKey::cart_damping, 0.4, ParameterResult::Role::fitted, 0.02, true);
  set(ParameterKey::pole_com, 0.4, ParameterResult::Role::fitted, 0.0, false);
  set(ParameterKey::pole_mass, 0.118, ParameterResult::Role::fixed, 0.0, true);
  r.fitted = {ParameterKey::cart_mass, ParameterKey::pole_com, ParameterKey::cart_damping};
  r.covariance = Eigen::Matrix3d::Zero();
  r.covariance(0, 0) = 1e-4, r.covariance(2, 2) = 4e-4, r.covariance(0, 2) = r.covariance(2, 0) = -0.6 * 0.01 * 0.02;
  r.covariance(1, 1) = 1.0;
  r.singular_values = Eigen::Vector3d(1.0, 0.5, 1e-9);
  r.combinations.push_back({"M + m", "kg", 0.818, 0.01, true, true});
  r.combinations.push_back({"m·l", "kg·m", 0.0472, 0.0, false, true});
  r.notes.push_back("pole.com is NOT identifiable from these logs");
  r.delay_steps = 2, r.delay_searched = true, r.physics_step = 1e-3;
  r.delay_trials = {{0, 3e-4, 4e-4, 10.0, 40}, {1, 2.5e-4, 3e-4, 12.0, 6}, {2, 2e-4, 2e-4, 15.0, 5}};
  r.iterations = 51, r.solver_seconds = 1.02, r.solver_cpu_seconds = 1.0;
  ExperimentResult e;
  e.source = "rig/<one & two>";
  e.samples = 3000, e.sample_interval = 1e-3, e.gravity = 9.8;
  e.replay_fitted = {4e-4, 1.4e-3, 12, 1.0};
  e.replay_given = {0.1, 0.34, 12, 1.0};
  for (int k = 0; k < 3000; ++k) {
    e.t.push_back(1e-3 * k);
    e.measured_theta.push_back(0.1 * std::sin(1e-3 * k));
    e.predicted_theta.push_back(0.1 * std::sin(1e-3 * k) + 1e-4);
    e.measured_x.push_back(0.01 * k * 1e-3);
    e.predicted_x.push_back(0.01 * k * 1e-3 - 2e-4);
  }
  r.experiments.push_back(e);
  return r;
}

TEST(IdentificationReport, ShowsIntervalsCorrelationsSingularValuesAndThePlotsOfEachExperiment) {
  const std::string page = identification_report_html(hand_made_result());
  EXPECT_EQ(page.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_NE(page.find("</html>"), std::string::npos);
  // The measured value with its interval: 0.7 ± 1.96 · 0.01.
  EXPECT_NE(page.find("0.6804 .. 0.7196"), std::string::npos) << page;
  EXPECT_NE(page.find("0.7984 .. 0.8376"), std::string::npos) << "M + m's interval";
  // The correlation of the two measured parameters, the unidentifiable one's row left out.
  EXPECT_NE(page.find(">-0.600<"), std::string::npos);
  EXPECT_EQ(count(page, ">+1.000<"), 2u);
  EXPECT_NE(page.find("1, 0.5, 1e-09"), std::string::npos) << "the singular values";
  EXPECT_NE(page.find("51 Ceres iterations"), std::string::npos);
  EXPECT_NE(page.find("20 ms per iteration"), std::string::npos);
  // Four charts per experiment: θ and x measured and fitted, both residuals.
  EXPECT_EQ(count(page, "<svg class=\"time-series\""), 4u);
  EXPECT_EQ(count(page, "<polyline"), 6u);
  // Text the user gave (the log's path) is escaped.
  EXPECT_NE(page.find("rig/&lt;one &amp; two&gt;"), std::string::npos);
  EXPECT_EQ(page.find("<one & two>"), std::string::npos);
  // The Bullet replay of both models.
  EXPECT_NE(page.find("identified model"), std::string::npos);
  EXPECT_NE(page.find("0.0014"), std::string::npos);
}

TEST(IdentificationReport, NeverShowsAValueForAParameterTheDataCannotDetermine) {
  const std::string page = identification_report_html(hand_made_result());
  const size_t row = page.find("<td>pole.com</td>");
  ASSERT_NE(row, std::string::npos);
  const std::string pole_com_row = page.substr(row, page.find("</tr>", row) - row);
  EXPECT_NE(pole_com_row.find("NOT identifiable"), std::string::npos) << pole_com_row;
  EXPECT_NE(pole_com_row.find("not measured"), std::string::npos) << pole_com_row;
  EXPECT_EQ(pole_com_row.find(">0.4<"), std::string::npos) << "the optimizer's point is not a measurement: " << pole_com_row;
  EXPECT_NE(page.find("pole.com is NOT identifiable from these logs"), std::string::npos) << "the note";
  const size_t combination = page.find("<td>m·l</td>");
  ASSERT_NE(combination, std::string::npos);
  EXPECT_NE(page.substr(combination, 120).find("not determined"), std::string::npos);
}

// Plots a 20 s log at 1 kHz with a bounded number of points per curve (the page stays small).
TEST(IdentificationReport, ShowsEachHeldOutLogsPredictionErrorsAndTheRatioToTheTrueModel) {
  IdentificationResult r = hand_made_result();
  EXPECT_EQ(identification_report_html(r).find("Held-out experiments"), std::string::npos);  // none given
  HoldoutResult h;
  h.source = "out/rig_seed2";
  h.horizon = 2.0;
  h.fitted = {0.0033, 0.0385, 12, 2.0};
  h.given = {0.104, 1.90, 12, 2.0};
  h.truth = ReplayError{0.0032, 0.0378, 12, 2.0};
  h.truth_description = "the run's own model with its model_overrides";
  h.ratio_theta = 1.02, h.ratio_x = 1.03;
  r.holdouts.push_back(h);
  HoldoutResult csv = h;
  csv.source = "rig.csv";
  csv.truth.reset(), csv.ratio_theta.reset(), csv.ratio_x.reset();
  csv.truth_description = "a CSV log says nothing of its rig";
  r.holdouts.push_back(csv);
  const std::string page = identification_report_html(r);
  EXPECT_NE(page.find("Held-out experiments"), std::string::npos);
  EXPECT_EQ(count(page, "<table class=\"holdout\">"), 2u);
  EXPECT_NE(page.find("out/rig_seed2"), std::string::npos);
  EXPECT_NE(page.find("fitted / true: θ 1.02, x 1.03"), std::string::npos);
  EXPECT_NE(page.find("No true model: a CSV log says nothing of its rig."), std::string::npos);
}

TEST(IdentificationReport, ThinsLongLogs) {
  IdentificationResult r = hand_made_result();
  ExperimentResult& e = r.experiments.front();
  for (int k = 3000; k < 20000; ++k) {
    e.t.push_back(1e-3 * k);
    e.measured_theta.push_back(0.0), e.predicted_theta.push_back(0.0), e.measured_x.push_back(0.0), e.predicted_x.push_back(0.0);
  }
  const std::string page = identification_report_html(r);
  EXPECT_LT(page.size(), 1'000'000u);
}

// write_identification writes report.html beside fit.json and identified.yaml, atomically (no
// temporary file is left).
TEST(IdentificationReport, IsWrittenWithTheOtherOutputs) {
  const std::filesystem::path dir = testing::fresh_directory("identification_report_outputs");
  write_identification(hand_made_result(), dir.string());
  EXPECT_TRUE(std::filesystem::exists(dir / "report.html"));
  size_t files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    ++files;
    EXPECT_EQ(entry.path().extension().string().find("tmp"), std::string::npos) << entry.path();
  }
  EXPECT_EQ(files, 3u);
  EXPECT_EQ(testing::read_file(dir / "report.html"), identification_report_html(hand_made_result()));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace cartpole::identify
