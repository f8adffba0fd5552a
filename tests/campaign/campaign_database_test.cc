// What a campaign directory's database accepts to resume, and what a failed creation leaves.
#include "cartpole/campaign/campaign_database.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include "cartpole/campaign/campaign_file.h"
#include "cartpole/core/error.h"
#include "tests/support/temp_files.h"

namespace cartpole {
namespace {

namespace fs = std::filesystem;
using cartpole::testing::fresh_directory;
using ::testing::HasSubstr;

std::string open_error(const Campaign& campaign, const std::string& directory) {
  try {
    CampaignDatabase::open_for(campaign, directory);
  } catch (const Error& e) {
    return e.what();
  }
  return "(opened)";
}

// grid_and_draws.yaml and its base, copied to `dir` so the base can be edited.
fs::path copy_campaign(const fs::path& dir) {
  const fs::path source = "tests/data/campaigns";
  std::string base = cartpole::testing::read_file(source / "short_lqr_scenario.yaml");
  const std::string model_line = "model: ../../../models/cartpole.urdf";
  if (base.find(model_line) == std::string::npos) throw std::runtime_error("the base's model line moved");
  base.replace(base.find(model_line), model_line.size(), "model: " + fs::absolute("models/cartpole.urdf").string());
  cartpole::testing::write_file(dir / "short_lqr_scenario.yaml", base);
  fs::copy_file(source / "grid_and_draws.yaml", dir / "campaign.yaml");
  return dir / "campaign.yaml";
}

TEST(CampaignDatabase, ResumesTheSameCampaignAndRefusesAnother) {
  const fs::path out = fresh_directory("database_resume");
  const Campaign campaign = load_campaign("tests/data/campaigns/grid_and_draws.yaml");
  { CampaignDatabase::open_for(campaign, out.string()); }
  EXPECT_EQ(CampaignDatabase::open_for(campaign, out.string()).meta("digest"), campaign.digest);
  Campaign other = campaign;
  other.resolved_text += "# another\n";
  other.digest = std::string(64, '0');
  EXPECT_THAT(open_error(other, out.string()), HasSubstr("holds another campaign ('grid_and_draws'"));
}

// The base scenario is named, not copied: editing it between two shards must not mix old and new
// runs in one database.
TEST(CampaignDatabase, AChangedBaseScenarioIsRefused) {
  const fs::path dir = fresh_directory("database_changed_base");
  const fs::path file = copy_campaign(dir / "campaign");
  const fs::path out = dir / "out";
  { CampaignDatabase::open_for(load_campaign(file.string()), out.string()); }
  std::string base = cartpole::testing::read_file(dir / "campaign" / "short_lqr_scenario.yaml");
  cartpole::testing::write_file(dir / "campaign" / "short_lqr_scenario.yaml", base + "# edited\n");
  const Campaign edited = load_campaign(file.string());
  EXPECT_THAT(open_error(edited, out.string()),
              HasSubstr("holds this campaign as it was on other input files: " +
                        fs::absolute(dir / "campaign" / "short_lqr_scenario.yaml").lexically_normal().string() +
                        " has changed (SHA-256 "));
  cartpole::testing::write_file(dir / "campaign" / "short_lqr_scenario.yaml", base);
  EXPECT_NO_THROW(CampaignDatabase::open_for(load_campaign(file.string()), out.string()));
}

// Every file a run reads identifies the campaign, not only the base's own model: a model named by
// an axis value that changed between two shards (or before a resume) is refused, by name.
TEST(CampaignDatabase, AChangedModelNamedByAnAxisValueIsRefusedNamingIt) {
  const fs::path dir = fresh_directory("database_changed_axis_model") / "campaign";
  copy_campaign(dir);
  const std::string urdf = cartpole::testing::read_file("models/cartpole.urdf");
  cartpole::testing::write_file(dir / "other.urdf", urdf);
  cartpole::testing::write_file(dir / "models.yaml", "base: short_lqr_scenario.yaml\nseed: 1\nvary:\n  - key: model\n"
                                                     "    values: [" + fs::absolute("models/cartpole.urdf").string() +
                                                     ", other.urdf]\n");
  const std::string other = fs::absolute(dir / "other.urdf").lexically_normal().string();
  const Campaign campaign = load_campaign((dir / "models.yaml").string());
  EXPECT_TRUE(std::any_of(campaign.input_files.begin(), campaign.input_files.end(),
                          [&](const InputFile& f) { return f.path == other; }));
  const fs::path out = dir.parent_path() / "out";
  { CampaignDatabase::open_for(campaign, out.string()); }
  cartpole::testing::write_file(dir / "other.urdf", urdf + "<!-- edited -->\n");
  const Campaign edited = load_campaign((dir / "models.yaml").string());
  EXPECT_NE(edited.digest, campaign.digest);
  EXPECT_THAT(open_error(edited, out.string()),
              HasSubstr("holds this campaign as it was on other input files: " + other + " has changed (SHA-256 "));
  cartpole::testing::write_file(dir / "other.urdf", urdf);
  EXPECT_NO_THROW(CampaignDatabase::open_for(load_campaign((dir / "models.yaml").string()), out.string()));
}

// A creation SQLite refuses (here two axes the loader would have refused, on one column) leaves
// no half-made campaign.sqlite behind to make the directory unusable.
TEST(CampaignDatabase, AFailedCreationLeavesNoDatabase) {
  const fs::path out = fresh_directory("database_failed_creation");
  Campaign campaign = load_campaign("tests/data/campaigns/grid_and_draws.yaml");
  campaign.axes.push_back(campaign.axes.front());
  EXPECT_THAT(open_error(campaign, out.string()), HasSubstr("duplicate column name"));
  EXPECT_EQ(cartpole::testing::directory_listing(out), std::vector<std::string>{});
  campaign.axes.pop_back();
  EXPECT_NO_THROW(CampaignDatabase::open_for(campaign, out.string()));
}

// A database file without tables (a creation cut short before its one transaction committed) is
// made afresh rather than refused as "not a campaign database".
TEST(CampaignDatabase, ADatabaseWithoutTablesIsMadeAfresh) {
  const fs::path out = fresh_directory("database_without_tables");
  cartpole::testing::write_file(out / "campaign.sqlite", "");
  const Campaign campaign = load_campaign("tests/data/campaigns/grid_and_draws.yaml");
  EXPECT_EQ(CampaignDatabase::open_for(campaign, out.string()).meta("digest"), campaign.digest);
}

}  // namespace
}  // namespace cartpole
