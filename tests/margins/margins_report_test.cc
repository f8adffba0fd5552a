// The page of a small real study: self-contained, escaped, with the bars, the region and the commands.
#include <gtest/gtest.h>

#include "src/margins/margins_output.h"
#include "src/report/html.h"

namespace cartpole {
namespace {

TEST(MarginsReport, ShowsTheBarsTheRegionAndTheCommandsOfEachBoundaryRun) {
  const MarginRuns runs("scenarios/lqr_balance.yaml", {"plant.engine=analytic", "duration=1", "name=<lqr&co>"},
                        PassCriterion::status);
  MarginStudySettings settings;
  settings.only = {"gain_down"};
  settings.tolerance = 0.05;
  settings.out = "margins_out";
  const MarginStudy study = run_margin_study(runs, settings);
  RegionSettings region_settings;
  region_settings.key_a = "theta";
  region_settings.key_b = "theta_dot";
  region_settings.rays = 4;
  region_settings.grid = 2;
  region_settings.tolerance = 0.1;
  region_settings.prescan_points = 2;
  const RegionOfAttraction region = find_region_of_attraction(runs, region_settings);
  const std::string page = margins_report_html(&study, &region, "scenarios/lqr_balance.yaml", "cartpole margins 'a b'");
  EXPECT_EQ(page.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_NE(page.find("Margins: &lt;lqr&amp;co&gt;"), std::string::npos);
  EXPECT_EQ(page.find("<lqr&co>"), std::string::npos);  // never unescaped
  EXPECT_NE(page.find("<svg class=\"margin-bars\""), std::string::npos);
  EXPECT_NE(page.find("<svg class=\"region\""), std::string::npos);
  EXPECT_NE(page.find("stroke-dasharray"), std::string::npos);  // the Lyapunov estimate
  EXPECT_NE(page.find(html_escape(study.rows.at(0).pass_command)), std::string::npos);
  EXPECT_NE(page.find("cartpole margins &#39;a b&#39;"), std::string::npos);
  EXPECT_EQ(page.find("<script"), std::string::npos);
}

}  // namespace
}  // namespace cartpole
