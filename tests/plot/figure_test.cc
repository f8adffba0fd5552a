#include "src/plot/figure.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "cartpole/core/error.h"
#include "tests/plot/png_image.h"

namespace cartpole {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("cartpole_figure_test_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

Figure sine_figure() {
  PlotSeries s;
  for (int i = 0; i <= 200; ++i) {
    s.x.push_back(0.05 * i);
    s.y.push_back(std::sin(0.05 * i));
  }
  return Figure{{PlotPanel{"sine", "t [s]", "y [1]", {s}, {{2.0, 4.0}}}}};
}

TEST(FigureTest, PngHasTheRequestedSizeAndIsNotBlank) {
  const fs::path dir = scratch("png");
  const std::string path = (dir / "sine.png").string();
  render_figure(sine_figure(), path, PlotFormat::png, 320, 240);
  const testing::PngImage image = testing::read_png(path);
  EXPECT_EQ(image.width, 320);
  EXPECT_EQ(image.height, 240);
  EXPECT_GT(image.distinct_colours(), 8u);                    // ink, series, shade, antialiasing
  EXPECT_GT(image.count(255, 228, 196), 500u);                // the shaded window [2, 4) s
  EXPECT_GT(image.count(255, 255, 255), 320u * 240u / 4);     // a white background
  // Atomic: no temporary file is left behind.
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
}

TEST(FigureTest, SvgIsWritten) {
  const fs::path dir = scratch("svg");
  const std::string path = (dir / "sine.svg").string();
  render_figure(sine_figure(), path, PlotFormat::svg, 320, 240);
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_THAT(text.str(), ::testing::HasSubstr("<svg"));
  EXPECT_THAT(text.str(), ::testing::HasSubstr("</svg>"));
}

TEST(FigureTest, SimplificationKeepsTransientsAndDropsFlatStretches) {
  PlotSeries s;
  for (int i = 0; i <= 1000; ++i) {  // a step at i = 500 on a flat line, 1000 samples over 10 px
    s.x.push_back(0.01 * i);
    s.y.push_back(i < 500 ? 0.0 : 1.0);
  }
  const PlotSeries kept = simplified_for_pixels(s, 1.0, 0.01);
  EXPECT_LT(kept.x.size(), 30u);
  EXPECT_GT(kept.x.size(), 10u);
  EXPECT_DOUBLE_EQ(kept.x.back(), 10.0);  // the end is always kept
  // The step survives: the first kept point with y = 1 is at the step.
  for (size_t i = 0; i < kept.y.size(); ++i) {
    if (kept.y[i] == 1.0) {
      EXPECT_DOUBLE_EQ(kept.x[i], 5.0);
      break;
    }
  }
}

TEST(FigureTest, BadRequestsAreErrorsNotCrashes) {
  EXPECT_THROW(render_figure(sine_figure(), "/nonexistent_dir/x.png", PlotFormat::png, 320, 240), Error);
  EXPECT_THROW(render_figure(sine_figure(), (scratch("small") / "x.png").string(), PlotFormat::png, 4, 4), Error);
  Figure empty{{PlotPanel{"empty", "t [s]", "y", {PlotSeries{}}, {}}}};
  const fs::path dir = scratch("empty");
  EXPECT_THROW(render_figure(empty, (dir / "x.png").string(), PlotFormat::png, 320, 240), Error);
  EXPECT_FALSE(fs::exists(dir / "x.png"));
}

}  // namespace
}  // namespace cartpole
