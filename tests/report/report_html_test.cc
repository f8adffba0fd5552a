// The HTML writer's escaping, the pass/fail map's cells and the histogram's bins.
#include <gtest/gtest.h>

#include <cmath>

#include "cartpole/core/error.h"
#include "src/report/charts.h"
#include "src/report/html.h"

namespace cartpole {
namespace {

TEST(HtmlEscape, EscapesEveryMarkupCharacter) {
  EXPECT_EQ(html_escape("a < b && c > d"), "a &lt; b &amp;&amp; c &gt; d");
  EXPECT_EQ(html_escape("say \"hi\" it's"), "say &quot;hi&quot; it&#39;s");
  EXPECT_EQ(html_escape("</script><img src=x onerror=alert(1)>"),
            "&lt;/script&gt;&lt;img src=x onerror=alert(1)&gt;");
  EXPECT_EQ(html_escape("&amp;"), "&amp;amp;");  // already-escaped text is text
  EXPECT_EQ(html_escape("θ ± 3 %"), "θ ± 3 %");  // UTF-8 passes through
  EXPECT_EQ(html_escape(""), "");
}

TEST(HtmlWriter, EscapesTextAndAttributesAndClosesInOrder) {
  HtmlWriter html;
  html.open("p", {{"title", "x\"><script>"}}).text("1 < 2").open("code").text("a&b");
  EXPECT_EQ(html.depth(), 2u);
  EXPECT_EQ(html.finish(), "<p title=\"x&quot;&gt;&lt;script&gt;\">1 &lt; 2<code>a&amp;b</code></p>");
  HtmlWriter other;
  other.empty("img", {{"src", "data:image/png;base64,AA=="}}).element("td", "<b>");
  EXPECT_EQ(other.finish(), "<img src=\"data:image/png;base64,AA==\"><td>&lt;b&gt;</td>");
  HtmlWriter nothing;
  EXPECT_THROW(nothing.close(), Error);
}

TEST(Base64, MatchesRfc4648Vectors) {
  EXPECT_EQ(base64_encode(""), "");
  EXPECT_EQ(base64_encode("f"), "Zg==");
  EXPECT_EQ(base64_encode("fo"), "Zm8=");
  EXPECT_EQ(base64_encode("foo"), "Zm9v");
  EXPECT_EQ(base64_encode("foob"), "Zm9vYg==");
  EXPECT_EQ(base64_encode("fooba"), "Zm9vYmE=");
  EXPECT_EQ(base64_encode("foobar"), "Zm9vYmFy");
  EXPECT_EQ(base64_encode(std::string("\xff\x00\x80", 3)), "/wCA");
  EXPECT_EQ(data_uri("image/png", "foo"), "data:image/png;base64,Zm9v");
}

RunRecord record(long long index, std::string mass, std::string theta, bool passed, std::string noise = "0") {
  RunRecord r;
  r.index = index;
  r.values = {{"mass", std::move(mass)}, {"theta", std::move(theta)}, {"noise", std::move(noise)}};
  r.passed = passed;
  r.status = "completed";
  return r;
}

TEST(PassMap, CountsRunsAndPassesPerGridCell) {
  // mass 0.1 / 0.2 / 0.3 (grid, file order), theta 0.1 / 0.6; some cells mixed, one empty.
  const std::vector<RunRecord> records = {
      record(0, "0.1", "0.1", true),  record(1, "0.1", "0.1", true),  record(2, "0.1", "0.6", false),
      record(3, "0.1", "0.6", true),  record(4, "0.2", "0.1", true),  record(5, "0.2", "0.1", false),
      record(6, "0.2", "0.1", false), record(7, "0.3", "0.6", false), record(8, "0.3", "0.6", false)};
  const std::vector<MapAxis> axes = map_axes(records, {"mass", "theta", "noise"}, {true, true, false});
  ASSERT_EQ(axes.size(), 3u);
  const PassMap map = compute_pass_map(records, axes[0], axes[1]);
  EXPECT_EQ(map.x_labels, (std::vector<std::string>{"0.1", "0.2", "0.3"}));
  EXPECT_EQ(map.y_labels, (std::vector<std::string>{"0.1", "0.6"}));
  ASSERT_EQ(map.cells.size(), 2u);
  ASSERT_EQ(map.cells[0].size(), 3u);
  EXPECT_EQ(map.cells[0][0].runs, 2);  // mass 0.1, theta 0.1
  EXPECT_EQ(map.cells[0][0].passed, 2);
  EXPECT_DOUBLE_EQ(map.cells[0][0].pass_fraction(), 1.0);
  EXPECT_EQ(map.cells[1][0].runs, 2);  // mass 0.1, theta 0.6
  EXPECT_DOUBLE_EQ(map.cells[1][0].pass_fraction(), 0.5);
  EXPECT_EQ(map.cells[0][1].runs, 3);  // mass 0.2, theta 0.1
  EXPECT_EQ(map.cells[0][1].passed, 1);
  EXPECT_NEAR(map.cells[0][1].pass_fraction(), 1.0 / 3.0, 1e-12);
  EXPECT_EQ(map.cells[1][1].runs, 0);  // mass 0.2, theta 0.6: no runs
  EXPECT_EQ(map.cells[0][2].runs, 0);
  EXPECT_EQ(map.cells[1][2].runs, 2);
  EXPECT_EQ(map.cells[1][2].passed, 0);
}

TEST(PassMap, GridAxesKeepFileOrderRandomChoicesSortByNumber) {
  const std::vector<RunRecord> records = {record(0, "0.3", "[0, 0, 1]", true, "200"),
                                          record(1, "0.1", "[0, 0, 0.5]", false, "50"),
                                          record(2, "0.2", "[0, 0, 1]", true, "100")};
  const std::vector<MapAxis> axes = map_axes(records, {"mass", "theta", "noise"}, {true, true, false});
  EXPECT_EQ(compute_pass_map(records, axes[0], axes[1]).x_labels, (std::vector<std::string>{"0.3", "0.1", "0.2"}));
  EXPECT_EQ(compute_pass_map(records, axes[1], axes[0]).x_labels,
            (std::vector<std::string>{"[0, 0, 1]", "[0, 0, 0.5]"}));
  EXPECT_EQ(axes[2].cut, MapAxis::Cut::values_numeric);
  EXPECT_EQ(compute_pass_map(records, axes[2], axes[0]).x_labels, (std::vector<std::string>{"50", "100", "200"}));
}

TEST(PassMap, RandomDrawsWithManyValuesAreBinned) {
  std::vector<RunRecord> records;
  for (int i = 0; i <= 20; ++i) {
    // noise 0, 0.05, ..., 1.0; passes below 0.5.
    records.push_back(record(i, "0.1", "0.1", i * 0.05 < 0.5, std::to_string(i * 0.05)));
  }
  const std::vector<MapAxis> axes = map_axes(records, {"mass", "theta", "noise"}, {false, false, false}, 12, 4);
  EXPECT_EQ(axes[0].cut, MapAxis::Cut::values_numeric);  // one value
  ASSERT_EQ(axes[2].cut, MapAxis::Cut::bins);
  const PassMap map = compute_pass_map(records, axes[2], MapAxis{});
  ASSERT_EQ(map.y_labels.size(), 1u);
  ASSERT_EQ(map.x_labels.size(), 4u);
  EXPECT_EQ(map.x_labels[0], "0..0.25");
  EXPECT_EQ(map.x_labels[3], "0.75..1");
  // [0, 0.25): 0, 0.05, ..., 0.2 = 5 runs; ...; [0.75, 1]: 0.75 ... 1.0 = 6 (the top value is in the last bin).
  EXPECT_EQ(map.cells[0][0].runs, 5);
  EXPECT_EQ(map.cells[0][0].passed, 5);
  EXPECT_EQ(map.cells[0][1].runs, 5);
  EXPECT_EQ(map.cells[0][1].passed, 5);
  EXPECT_EQ(map.cells[0][2].runs, 5);
  EXPECT_EQ(map.cells[0][2].passed, 0);
  EXPECT_EQ(map.cells[0][3].runs, 6);
  long long total = 0;
  for (const MapCell& c : map.cells[0]) total += c.runs;
  EXPECT_EQ(total, 21);
}

TEST(PassMap, ABinnedAxisWithATextValueIsAnError) {
  MapAxis axis;
  axis.key = "noise";
  axis.cut = MapAxis::Cut::bins;
  EXPECT_THROW(compute_pass_map({record(0, "0.1", "0.1", true, "abc")}, axis, MapAxis{}), Error);
}

TEST(PassMap, PairsOfGridAxesElseOfAllAxes) {
  EXPECT_EQ(map_pairs({true, true, false, false}), (std::vector<std::pair<int, int>>{{0, 1}}));
  EXPECT_EQ(map_pairs({true, false, true, true}), (std::vector<std::pair<int, int>>{{0, 2}, {0, 3}, {2, 3}}));
  EXPECT_EQ(map_pairs({false, true, false}), (std::vector<std::pair<int, int>>{{0, 1}, {0, 2}, {1, 2}}));
  EXPECT_EQ(map_pairs({false}), (std::vector<std::pair<int, int>>{{0, -1}}));
  EXPECT_TRUE(map_pairs({}).empty());
}

TEST(PassMap, SvgHasOneCellPerGridPointAndEscapesLabels) {
  const std::vector<RunRecord> records = {record(0, "<a>", "0.1", true), record(1, "b&c", "0.1", false)};
  const std::vector<MapAxis> axes = map_axes(records, {"mass", "theta", "noise"}, {true, true, false});
  const std::string svg = pass_map_svg(compute_pass_map(records, axes[0], axes[1]), "base: \"pass\"");
  EXPECT_EQ(svg.rfind("<svg class=\"heatmap\"", 0), 0u);
  size_t cells = 0;
  for (size_t at = svg.find("class=\"cell\""); at != std::string::npos; at = svg.find("class=\"cell\"", at + 1)) ++cells;
  EXPECT_EQ(cells, 2u);
  EXPECT_EQ(svg.find("<a>"), std::string::npos);
  EXPECT_NE(svg.find("&lt;a&gt;"), std::string::npos);
  EXPECT_NE(svg.find("b&amp;c"), std::string::npos);
  EXPECT_NE(svg.find("1/1"), std::string::npos);
  EXPECT_NE(svg.find("0/1"), std::string::npos);
  EXPECT_NE(svg.find("fill=\"" + pass_colour(1.0) + "\""), std::string::npos);
}

TEST(PassColour, RunsFromRedThroughYellowToGreen) {
  EXPECT_EQ(pass_colour(0.0), "#d73027");
  EXPECT_EQ(pass_colour(0.5), "#fee08b");
  EXPECT_EQ(pass_colour(1.0), "#1a9850");
  EXPECT_EQ(pass_colour(-1.0), "#d73027");
  EXPECT_EQ(pass_colour(2.0), "#1a9850");
}

TEST(Histogram, EqualWidthBinsWithTheTopValueInTheLastBin) {
  const Histogram h = compute_histogram({{0, 1, 2, 3, 4}}, 4);
  EXPECT_DOUBLE_EQ(h.low, 0.0);
  EXPECT_DOUBLE_EQ(h.high, 4.0);
  EXPECT_DOUBLE_EQ(h.bin_width(), 1.0);
  EXPECT_EQ(h.counts, (std::vector<std::vector<long long>>{{1, 1, 1, 2}}));
}

TEST(Histogram, SeriesShareTheBinsAndNonFiniteValuesAreNotCounted) {
  const Histogram h = compute_histogram({{0.0, 0.5, NAN}, {1.0, INFINITY, 0.9}}, 2);
  EXPECT_DOUBLE_EQ(h.low, 0.0);
  EXPECT_DOUBLE_EQ(h.high, 1.0);
  EXPECT_EQ(h.counts, (std::vector<std::vector<long long>>{{1, 1}, {0, 2}}));
}

TEST(Histogram, ANearbyBoundWidensTheRangeAFarOneDoesNot) {
  const Histogram near = compute_histogram({{0, 1, 2}}, 5, {3.0});
  EXPECT_DOUBLE_EQ(near.low, 0.0);
  EXPECT_DOUBLE_EQ(near.high, 3.0);
  const Histogram far = compute_histogram({{0, 1, 2}}, 5, {100.0});
  EXPECT_DOUBLE_EQ(far.high, 2.0);
}

TEST(Histogram, EqualValuesGetARangeAroundThem) {
  const Histogram h = compute_histogram({{2.0, 2.0, 2.0}}, 3);
  EXPECT_LT(h.low, 2.0);
  EXPECT_GT(h.high, 2.0);
  EXPECT_EQ(h.counts, (std::vector<std::vector<long long>>{{0, 3, 0}}));
  const Histogram zero = compute_histogram({{0.0}}, 1);
  EXPECT_DOUBLE_EQ(zero.low, -0.5);
  EXPECT_DOUBLE_EQ(zero.high, 0.5);
  EXPECT_THROW(compute_histogram({{1.0}}, 0), Error);
}

TEST(Histogram, SvgDrawsBoundsAsLinesAndNamesOnesOffTheChart) {
  const Histogram h = compute_histogram({{0.0, 0.1, 0.2}}, 4);
  const std::string svg = histogram_svg(h, {"base"}, {{0.15, "max 0.15"}, {9.0, "max <9>"}}, "theta", "theta [rad]");
  EXPECT_EQ(svg.rfind("<svg class=\"histogram\"", 0), 0u);
  EXPECT_NE(svg.find("class=\"bound\""), std::string::npos);
  EXPECT_NE(svg.find("max &lt;9&gt; (off the chart)"), std::string::npos);
}

}  // namespace
}  // namespace cartpole
