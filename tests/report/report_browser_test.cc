// The report pages in a real headless browser (Debian's chromium): a small campaign
// (tests/data/campaigns/grid_and_draws.yaml, 24 runs per configuration, kept no run directory so
// its worst runs are re-run for the page) and one run directory with a video and a golden check,
// both made by the cartpole binary as a user would, and the page of `cartpole identify`. Each page must load without a console error,
// hold the expected charts (<svg class="heatmap"> / <svg class="histogram">) and <video>
// elements, reference nothing on the network, and render to a screenshot that is not blank.
#include <gtest/gtest.h>
#include <png.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include "tests/support/temp_files.h"

namespace cartpole {
namespace {

namespace fs = std::filesystem;
using cartpole::testing::fresh_directory;
using cartpole::testing::read_file;
using cartpole::testing::write_file;

std::string chromium() {
  const char* override_path = std::getenv("CARTPOLE_CHROMIUM");
  return override_path ? override_path : "/usr/bin/chromium";
}

int shell(const std::string& command) {
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

size_t count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

struct Browsed {
  std::string dom;
  std::string log;  // chromium's stderr, console messages included
};

// Loads `page` headless: the DOM after load, and a screenshot.
Browsed browse(const fs::path& page, const fs::path& screenshot) {
  const fs::path dir = page.parent_path();
  const std::string common = " --headless=new --no-sandbox --disable-gpu --enable-logging=stderr --v=0"
                             " --window-size=1200,2000 --user-data-dir=" + (dir / "chromium_profile").string();
  const std::string url = "file://" + fs::absolute(page).string();
  Browsed b;
  const fs::path dom = dir / "dom.html", log = dir / "chromium_dom.log", shot_log = dir / "chromium_shot.log";
  EXPECT_EQ(shell("timeout 120 " + chromium() + common + " --dump-dom " + url + " > " + dom.string() + " 2> " +
                  log.string()), 0) << read_file(log);
  EXPECT_EQ(shell("timeout 120 " + chromium() + common + " --screenshot=" + screenshot.string() + " " + url + " > /dev/null 2> " +
                  shot_log.string()), 0) << read_file(shot_log);
  b.dom = read_file(dom);
  b.log = read_file(log) + read_file(shot_log);
  return b;
}

// Console errors and uncaught exceptions (dbus, GPU and sandbox warnings are harmless here).
void expect_no_page_errors(const Browsed& b) {
  std::istringstream lines(b.log);
  for (std::string line; std::getline(lines, line);) {
    const bool console = line.find("CONSOLE") != std::string::npos;
    EXPECT_EQ(line.find("Uncaught"), std::string::npos) << line;
    EXPECT_FALSE(console && (line.find("ERROR") != std::string::npos || line.find("Failed to load") != std::string::npos ||
                             line.find("net::ERR") != std::string::npos))
        << line;
  }
}

// Nothing is fetched from anywhere but the page itself: no http(s) or protocol-relative URL in a
// src, href or CSS url(), and no script at all.
void expect_self_contained(const std::string& html) {
  const std::regex external(R"((src|href)\s*=\s*"(https?:|//)|url\(\s*['"]?(https?:|//))", std::regex::icase);
  EXPECT_FALSE(std::regex_search(html, external));
  EXPECT_EQ(count(html, "<script"), 0u);
  EXPECT_EQ(count(html, "<link"), 0u);
}

// The screenshot decodes and is not one flat colour (a blank or failed page is).
void expect_not_blank(const fs::path& png_path) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  ASSERT_NE(png_image_begin_read_from_file(&image, png_path.c_str()), 0) << png_path << ": " << image.message;
  image.format = PNG_FORMAT_RGB;
  std::vector<png_byte> pixels(PNG_IMAGE_SIZE(image));
  ASSERT_NE(png_image_finish_read(&image, nullptr, pixels.data(), 0, nullptr), 0) << image.message;
  EXPECT_EQ(image.width, 1200u);
  std::set<unsigned> colours;
  size_t not_white = 0;
  for (size_t i = 0; i + 2 < pixels.size(); i += 3) {
    const unsigned c = unsigned(pixels[i]) << 16 | unsigned(pixels[i + 1]) << 8 | pixels[i + 2];
    colours.insert(c);
    if (c != 0xffffffu) ++not_white;
  }
  EXPECT_GT(colours.size(), 16u) << png_path << " has " << colours.size() << " colours";
  EXPECT_GT(not_white, pixels.size() / 3 / 100) << png_path << ": under 1 % of the pixels are not white";
}

class ReportBrowserTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::exists(chromium())) {
      FAIL() << chromium() << " not found: the report tests need a headless Chromium. Install it with "
                "`apt-get install -y --no-install-recommends chromium` (scripts/setup.sh does), or point "
                "CARTPOLE_CHROMIUM at one.";
    }
  }
};

TEST_F(ReportBrowserTest, CampaignPageLoadsWithMapsHistogramsAndWorstRuns) {
  const fs::path dir = fresh_directory("report_campaign");
  const fs::path out = dir / "campaign";
  ASSERT_EQ(shell(std::string(CARTPOLE_BINARY) + " campaign tests/data/campaigns/grid_and_draws.yaml --out " +
                  out.string() + " --workers 2 --keep-telemetry none > " + (dir / "campaign.log").string()), 0)
      << read_file(dir / "campaign.log");
  const std::string log = read_file(dir / "campaign.log");
  EXPECT_NE(log.find("report     " + (out / "report.html").string()), std::string::npos) << log;
  ASSERT_TRUE(fs::exists(out / "report.html"));
  // `campaign report` remakes it.
  fs::remove(out / "report.html");
  ASSERT_EQ(shell(std::string(CARTPOLE_BINARY) + " campaign report " + out.string() + " > /dev/null"), 0);
  const std::string html = read_file(out / "report.html");
  expect_self_contained(html);

  const Browsed b = browse(out / "report.html", dir / "campaign.png");
  expect_no_page_errors(b);
  // Grid axes pole mass x theta0: one map per configuration (base, compare).
  EXPECT_EQ(count(b.dom, "<svg class=\"heatmap\""), 2u);
  EXPECT_EQ(count(b.dom, "class=\"cell\""), 2u * 3u * 2u);
  // One histogram per metric with a value in some run.
  const nlohmann::json summary = nlohmann::json::parse(read_file(out / "summary.json"));
  size_t with_values = 0;
  for (const auto& [name, m] : summary["base"]["metrics"].items()) {
    if (m["count"].get<long long>() > 0 || summary["compare"]["metrics"][name]["count"].get<long long>() > 0) ++with_values;
  }
  EXPECT_GT(with_values, 5u);
  EXPECT_EQ(count(b.dom, "<svg class=\"histogram\""), with_values);
  EXPECT_GE(count(b.dom, "class=\"bound\""), 1u);  // theta_peak_abs <= 0.5
  // The pass-rate table, the worst-runs table with its commands, three worst runs in full.
  EXPECT_EQ(count(b.dom, "<tr class=\"pass-rate\""), 2u);
  EXPECT_NE(b.dom.find("Paired outcomes"), std::string::npos);
  EXPECT_NE(b.dom.find("cartpole campaign show " + out.string() + " --run "), std::string::npos);
  EXPECT_EQ(count(b.dom, "<div class=\"run-media\""), 3u);
  EXPECT_EQ(count(b.dom, "Re-run in-process for this page"), 3u);
#if CARTPOLE_WITH_PLOTS
  EXPECT_GE(count(b.dom, "<img src=\"data:image/png;base64,"), 3u * 5u);
#endif
#if CARTPOLE_WITH_RENDER
  EXPECT_EQ(count(b.dom, "<video"), 3u);
#endif
  expect_not_blank(dir / "campaign.png");
}

TEST_F(ReportBrowserTest, RunPageLoadsWithMetricsGoldenPlotsAndVideo) {
  const fs::path dir = fresh_directory("report_run");
  const fs::path run = dir / "run";
  const std::string video = CARTPOLE_WITH_RENDER ? " --video" : "";
  ASSERT_EQ(shell(std::string(CARTPOLE_BINARY) + " run tests/data/campaigns/short_lqr_scenario.yaml --quiet --out " +
                  run.string() + video), 0);
  // Before any check the page says there is none.
  ASSERT_EQ(shell(std::string(CARTPOLE_BINARY) + " report " + run.string() + " > /dev/null"), 0);
  EXPECT_NE(read_file(run / "report.html").find("No golden check was made"), std::string::npos);
  write_file(dir / "golden.json", R"({"scenario": "short_lqr", "status": "completed", "source": "report test",
    "metrics": {"theta_peak_abs": {"expected": 0.1, "abs_tol": 1e-9, "why": "theta0 = 0.1 is the peak"},
                "t_end": {"expected": 1.0, "abs_tol": 1e-9, "why": "duration"}}})");
  ASSERT_EQ(shell(std::string(CARTPOLE_BINARY) + " check " + run.string() + " --golden " + (dir / "golden.json").string() +
                  " > /dev/null"), 0);
  ASSERT_TRUE(fs::exists(run / "golden_check.json"));
  ASSERT_EQ(shell(std::string(CARTPOLE_BINARY) + " report " + run.string() + " > /dev/null"), 0);
  const std::string html = read_file(run / "report.html");
  expect_self_contained(html);

  const Browsed b = browse(run / "report.html", dir / "run.png");
  expect_no_page_errors(b);
  EXPECT_NE(b.dom.find("Run report: short_lqr"), std::string::npos);
  EXPECT_NE(b.dom.find("theta_peak_abs"), std::string::npos);
  EXPECT_NE(b.dom.find("golden_check.json"), std::string::npos);
  EXPECT_EQ(count(b.dom, "<td class=\"pass\">PASS</td>"), 4u);  // scenario, status and the two metrics
#if CARTPOLE_WITH_PLOTS
  EXPECT_GE(count(b.dom, "<img src=\"data:image/png;base64,"), 5u);
#endif
  EXPECT_NE(b.dom.find("Model conventions"), std::string::npos);
  EXPECT_NE(b.dom.find("upright_joint_angle"), std::string::npos);
  EXPECT_NE(b.dom.find("Controller nominal"), std::string::npos);
  EXPECT_NE(b.dom.find("Fully resolved scenario"), std::string::npos);
#if CARTPOLE_WITH_RENDER
  EXPECT_EQ(count(b.dom, "<video"), 1u);
  EXPECT_NE(b.dom.find("src=\"data:video/mp4;base64,"), std::string::npos);
#else
  EXPECT_NE(b.dom.find("No video.mp4"), std::string::npos);
#endif
  expect_not_blank(dir / "run.png");
}

// `cartpole identify`'s page (src/identify/identification_report.cc) on the 3 s simulated rig of
// the identification tests: its tables and its four charts per experiment load and render.
TEST_F(ReportBrowserTest, IdentifyPageLoadsWithParametersCorrelationsAndFitCharts) {
  const fs::path dir = fresh_directory("report_identify");
  const fs::path rig = dir / "rig", out = dir / "identified";
  // A short log and three parameters: the page is what is tested here (the fit's accuracy is
  // tests/identify's), and a whole fit takes minutes under ASan.
  ASSERT_EQ(shell(std::string(CARTPOLE_BINARY) + " run tests/data/identify/simulated_rig.yaml --set duration=1.5 --quiet --out " +
                  rig.string()),
            0);
  ASSERT_EQ(shell(std::string(CARTPOLE_BINARY) + " identify --model models/cartpole.urdf --log " + rig.string() +
                  " --fit cart.mass --fit pole.com --fit cart.damping --fix pole.mass=0.2 --fix input.delay=2 --out " +
                  out.string() + " > " + (dir / "identify.log").string()),
            0)
      << read_file(dir / "identify.log");
  const std::string html = read_file(out / "report.html");
  expect_self_contained(html);
  const Browsed b = browse(out / "report.html", dir / "identify.png");
  expect_no_page_errors(b);
  EXPECT_NE(b.dom.find("System identification"), std::string::npos);
  EXPECT_NE(b.dom.find("<table class=\"parameters\">"), std::string::npos);
  EXPECT_NE(b.dom.find("<table class=\"correlation\">"), std::string::npos);
  EXPECT_NE(b.dom.find("class=\"singular-values\""), std::string::npos);
  EXPECT_NE(b.dom.find("Bullet replay"), std::string::npos);
  EXPECT_EQ(count(b.dom, "<svg class=\"time-series\""), 4u);
  expect_not_blank(dir / "identify.png");
}

}  // namespace
}  // namespace cartpole
