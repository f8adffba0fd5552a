// The campaign distributions: the built-ins draw what they drew before they were a registry, their
// field tables list what they read, and a new distribution is one definition plus one registration
// (`triangular` below, registered by this test alone).
#include "src/campaign/distribution_registry.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "cartpole/campaign/campaign_file.h"
#include "src/campaign/campaign_database.h"
#include "src/campaign/run_plan.h"
#include "src/core/number_format.h"
#include "tests/support/temp_files.h"

namespace cartpole {
namespace {

using ::testing::HasSubstr;
const std::string kDir = "tests/data/campaigns/";

// ---- A distribution as a user adds one: this block and the registration in register_triangular().

// `triangular: {low, mode, high}`: the triangle density on [low, high] peaking at mode, drawn by
// inverting its distribution function at one uniform.
class TriangularRecipe final : public DistributionRecipe {
 public:
  TriangularRecipe(double low, double mode, double high) : low_(low), mode_(mode), high_(high) {}
  std::string draw(SplitMix64& rng) const override {
    const double u = rng.unit(), span = high_ - low_;
    const double x = u < (mode_ - low_) / span ? low_ + std::sqrt(u * span * (mode_ - low_))
                                               : high_ - std::sqrt((1.0 - u) * span * (high_ - mode_));
    return format_double(x);
  }
  std::string centre() const override { return format_double(mode_); }

 private:
  double low_, mode_, high_;
};

Distribution triangular_distribution() {
  return {.name = "triangular",
          .description = "the triangle density on [low, high], peaking at mode",
          .example = "triangular: {low: 0, mode: 0.2, high: 1}",
          .fields = {{"low", "as key", std::nullopt, "the least value"},
                     {"mode", "as key", std::nullopt, "the likeliest value, in [low, high]"},
                     {"high", "as key", std::nullopt, "the greatest value, above low"}},
          .read = [](YamlReader& axis, const std::string& name) -> std::shared_ptr<const DistributionRecipe> {
            YamlReader d = axis.mapping(name);
            const double low = finite_number(d, "low", Domain::any);
            const double mode = finite_number(d, "mode", Domain::any);
            const double high = finite_number(d, "high", Domain::any);
            if (!(low < high) || !std::isfinite(high - low)) d.fail("high", "expected high > low");
            if (!(low <= mode && mode <= high)) d.fail("mode", "expected low <= mode <= high");
            d.finish();
            return std::make_shared<TriangularRecipe>(low, mode, high);
          }};
}

void register_triangular() {
  if (distribution_registry().find("triangular") == nullptr) distribution_registry().add(triangular_distribution());
}

// ---- The tests.

// The draws of every built-in, pinned as they were before the distributions were a registry: the
// plan of an existing campaign (its database, a resumed run, a shard) must not move.
TEST(DistributionRegistry, BuiltInsDrawWhatTheyDrewBefore) {
  const Campaign every = load_campaign(kDir + "every_distribution.yaml");
  const std::vector<std::pair<std::uint64_t, std::vector<std::string>>> pinned = {
      {1401475285, {"0.17521325523025724", "0.0005479687051053025", "0.03917358961318701", "0.1"}},
      {747452171, {"-0.02415776362839024", "0.0005224282529996485", "0.059308062142089904", "0.1"}},
      {862141941, {"0.13992175224500714", "0.00044205434658550156", "0.07725896065364853", "0.2"}},
  };
  ASSERT_EQ(every.runs(), 3);
  for (long long i = 0; i < every.runs(); ++i) {
    const PlannedRun run = plan_run(every, i);
    EXPECT_EQ(run.seed, pinned[i].first) << i;
    ASSERT_EQ(run.values.size(), 4u);
    for (size_t a = 0; a < 4; ++a) {
      EXPECT_EQ(run.values[a].second, pinned[i].second[a]) << i << " " << run.values[a].first;
    }
  }
  // uniform and choice beside grid axes, whose coordinates take no draw.
  const Campaign grid = load_campaign(kDir + "grid_and_draws.yaml");
  const std::vector<std::pair<std::uint64_t, std::vector<std::string>>> grid_pinned = {
      {531547732, {"0.1", "0.1", "0.0005929608237072736", "0.0"}},
      {2112518682, {"0.1", "0.1", "0.0009640179613893316", "-0.1"}},
      {924389580, {"0.1", "0.1", "0.0005419287467955427", "-0.1"}},
      {1676107660, {"0.1", "0.1", "0.00019910166914791034", "0.1"}},
      {64618732, {"0.1", "0.6", "0.0006042858220778134", "0.1"}},
      {547067971, {"0.1", "0.6", "0.0002677951974080461", "0.1"}},
  };
  for (size_t i = 0; i < grid_pinned.size(); ++i) {
    const PlannedRun run = plan_run(grid, static_cast<long long>(i));
    EXPECT_EQ(run.seed, grid_pinned[i].first) << i;
    std::vector<std::string> values;
    for (const auto& [key, value] : run.values) values.push_back(value);
    EXPECT_EQ(values, grid_pinned[i].second) << i;
  }
}

// Each registered distribution (the test's own included) reads exactly the fields its table lists,
// from the example `cartpole list distributions` shows; one without fields is written as a list.
TEST(DistributionRegistry, FieldTablesMatchWhatEachReadsFromItsExample) {
  register_triangular();
  for (const Distribution& d : distribution_registry().entries()) {
    ASSERT_EQ(d.example.rfind(d.name + ": ", 0), 0u) << d.name << ": the example writes the distribution's key";
    auto source = std::make_shared<YamlSource>();
    source->file = "test.yaml";
    YAML::Node resolved(YAML::NodeType::Map);
    YamlReader axis(YAML::Load("{" + d.example + "}"), "vary[0]", source, resolved);
    ASSERT_NE(d.read(axis, d.name), nullptr) << d.name;
    axis.finish();
    const YAML::Node read = resolved[d.name];
    if (d.fields.empty()) {
      EXPECT_TRUE(read.IsSequence()) << d.name << ": a distribution without fields is written as a list";
      continue;
    }
    ASSERT_TRUE(read.IsMap()) << d.name;
    std::set<std::string> read_keys, listed;
    for (const auto& item : read) read_keys.insert(item.first.Scalar());
    for (const FieldInfo& f : d.fields) listed.insert(f.name);
    EXPECT_EQ(read_keys, listed) << d.name;
    EXPECT_FALSE(d.description.empty()) << d.name;
  }
}

TEST(DistributionRegistry, TheCentreIsTheValueACampaignChecksTheBaseWith) {
  auto centre = [](const std::string& name, const std::string& settings) {
    auto source = std::make_shared<YamlSource>();
    source->file = "test.yaml";
    YamlReader axis(YAML::Load("{" + name + ": " + settings + "}"), "vary[0]", source, YAML::Node(YAML::NodeType::Map));
    return distribution_registry().get(name, "test").read(axis, name)->centre();
  };
  EXPECT_EQ(centre("uniform", "{low: 1, high: 2}"), "1.5");
  EXPECT_EQ(centre("normal", "{mean: -3, std: 1}"), "-3");
  EXPECT_EQ(centre("lognormal", "{mu: 0, sigma: 1}"), "1");
  EXPECT_EQ(centre("choice", "[{a: 1}, b]"), "{a: 1}");
}

// A distribution may not take a name an axis already gives another meaning.
TEST(DistributionRegistry, RefusesTheNamesOfAnAxisOtherKeys) {
  for (const std::string name : {"key", "values", "linspace", "logspace", "search"}) {
    DistributionRegistry registry("campaign distribution");
    Distribution d = triangular_distribution();
    d.name = name;
    try {
      registry.add(d);
      ADD_FAILURE() << name << " was registered";
    } catch (const Error& e) {
      EXPECT_THAT(e.what(), HasSubstr("campaign distribution registry: '" + name + "' is a key of every campaign axis "
                                      "(key, values, linspace, logspace, search), not a name a distribution can take"));
    }
  }
  DistributionRegistry registry("campaign distribution");
  registry.add(triangular_distribution());
  EXPECT_THROW(registry.add(triangular_distribution()), Error);  // taken
}

// The new distribution, registered from here, is an axis kind like the built-ins: the campaign
// loads (checking the base with its centre), plans runs from it, its mistakes are errors at their
// line, the axis messages list it, and the results database records its name as the axis's kind.
TEST(DistributionRegistry, ANewDistributionIsOneDefinitionAndOneRegistration) {
  register_triangular();
  const Campaign c = load_campaign(kDir + "test_distribution.yaml");
  ASSERT_EQ(c.axes.size(), 2u);
  EXPECT_TRUE(c.axes[1].random());
  EXPECT_EQ(axis_kind_name(c.axes[1]), "triangular");
  EXPECT_EQ(c.runs(), 4000);
  double sum = 0.0;
  for (long long i = 0; i < c.runs(); ++i) {
    const PlannedRun run = plan_run(c, i);
    const double v = std::stod(run.values[1].second);
    EXPECT_GE(v, 0.0);
    EXPECT_LE(v, 1.0e-3);
    sum += v;
    EXPECT_EQ(plan_run(c, i).values, run.values);  // a pure function of the index
  }
  EXPECT_NEAR(sum / static_cast<double>(c.runs()), (0.0 + 2.0e-4 + 1.0e-3) / 3.0, 1e-5);

  // Mistakes in copies of the fixture, its base named by its absolute path.
  const std::filesystem::path scratch = testing::fresh_directory("triangular");
  std::string text = testing::read_file(kDir + "test_distribution.yaml");
  const std::string base = "base: short_lqr_scenario.yaml";
  text.replace(text.find(base), base.size(),
               "base: " + std::filesystem::absolute(kDir + "short_lqr_scenario.yaml").string());
  auto written = [&](const std::string& name, const std::string& from, const std::string& to) {
    std::string changed = text;
    changed.replace(changed.find(from), from.size(), to);
    testing::write_file(scratch / name, changed);
    return (scratch / name).string();
  };
  try {
    load_campaign(written("bad_mode.yaml", "mode: 2.0e-4", "mode: 2.0e-3"));
    ADD_FAILURE() << "a mode above high loaded";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("bad_mode.yaml:11: vary[1].triangular.mode: expected low <= mode <= high"));
  }
  try {
    load_campaign(written("bad_two.yaml", "    values: [0.1, 0.2]", "    values: [0.1, 0.2]\n    triangular: {}"));
    ADD_FAILURE() << "two kinds loaded";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("bad_two.yaml:8: vary[0].key: axis 'initial_state.theta' needs exactly one of "
                                    "values, linspace, logspace, uniform, normal, lognormal, choice, triangular, search "
                                    "(found 2)"));
  }

  const std::filesystem::path out = testing::fresh_directory("triangular_database");
  {
    const CampaignDatabase created = CampaignDatabase::open_for(c, out.string());
    EXPECT_EQ(created.meta_lines("axis_kinds"), (std::vector<std::string>{"grid", "triangular"}));
  }
  // Read back from the text the database keeps, the axis draws the same values.
  const CampaignDatabase reopened = CampaignDatabase::open_existing(out.string());
  EXPECT_EQ(plan_run(reopened.campaign(), 7).values, plan_run(c, 7).values);
}

}  // namespace
}  // namespace cartpole
