// campaign merge: the merged database is written only on success, never into an input, and its
// completeness is counted by the plan's (run index, configuration) keys.
#include "src/campaign/campaign_merge.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "src/campaign/campaign_database.h"
#include "cartpole/campaign/campaign_runner.h"
#include "cartpole/core/error.h"
#include "tests/support/temp_files.h"

namespace cartpole {
namespace {

namespace fs = std::filesystem;
using cartpole::testing::fresh_directory;

const Campaign& campaign() {
  static const Campaign c = load_campaign("tests/data/campaigns/grid_and_draws.yaml");
  return c;
}

void run_shard(const std::string& directory, int shard, int shards) {
  CampaignRunOptions options;
  options.out = directory;
  options.workers = 2;
  options.shard = shard;
  options.shards = shards;
  options.keep = KeepTelemetry::none;
  run_campaign(campaign(), options);
}

std::vector<std::string> three_shards(const std::string& name) {
  std::vector<std::string> dirs;
  for (int k = 1; k <= 3; ++k) {
    dirs.push_back(fresh_directory(name + std::to_string(k)).string());
    run_shard(dirs.back(), k, 3);
  }
  return dirs;
}

std::string merge_error(const std::vector<std::string>& shards, const std::string& out) {
  try {
    merge_campaign_shards(shards, out);
  } catch (const Error& e) {
    return e.what();
  }
  return "(merged)";
}

TEST(CampaignMerge, AMergeThatFailsHalfWayLeavesNoDatabase) {
  const std::vector<std::string> shards = three_shards("merge_fails_shard_");
  // The third shard's copy of a row of the first differs (a shard made by other code).
  const fs::path odd = fresh_directory("merge_fails_odd");
  {
    RunRecord r = CampaignDatabase::open_existing(shards[0]).records().front();  // run 0, base
    r.message = "from another build";
    CampaignDatabase::open_for(campaign(), odd.string()).insert(r);
  }
  const fs::path out = fresh_directory("merge_fails_out");
  EXPECT_THAT(merge_error({shards[0], shards[1], odd.string()}, out.string()),
              ::testing::HasSubstr("run 0 (base) differs from the same run in"));
  // Nothing but the lock file: no database, no temporary.
  EXPECT_EQ(cartpole::testing::directory_listing(out), std::vector<std::string>{(out / ".cartpole.lock").string() + " " +
                                                                                std::to_string(fs::file_size(out / ".cartpole.lock"))});
  // An existing merged database is left as it was.
  merge_campaign_shards({shards[0]}, out.string());
  const std::vector<RunRecord> before = CampaignDatabase::open_existing(out.string()).records();
  EXPECT_THAT(merge_error({shards[1], odd.string()}, out.string()), ::testing::HasSubstr("differs"));
  EXPECT_EQ(CampaignDatabase::open_existing(out.string()).records(), before);
}

TEST(CampaignMerge, OutNamingAShardIsRefusedUnderAnySpelling) {
  const std::vector<std::string> shards = three_shards("merge_into_input_shard_");
  const std::vector<std::string> listing = cartpole::testing::directory_listing(shards[1]);
  const fs::path links = fresh_directory("merge_into_input_links");
  fs::create_directory_symlink(shards[1], links / "link");
  for (const std::string& out : {shards[1], shards[1] + "/", shards[1] + "/../" + fs::path(shards[1]).filename().string(),
                                 (links / "link").string()}) {
    EXPECT_EQ(merge_error(shards, out), "--out " + out + ": is the shard directory " + shards[1] +
                                            "; a merge never rewrites one of its inputs: merge into another directory");
  }
  // A database hard-linked into another directory is the same input too.
  const fs::path linked = fresh_directory("merge_into_input_hard_link");
  fs::create_hard_link(fs::path(shards[2]) / "campaign.sqlite", linked / "campaign.sqlite");
  EXPECT_THAT(merge_error({shards[0], shards[2]}, linked.string()), ::testing::HasSubstr("its campaign.sqlite is the database of shard"));
  EXPECT_EQ(cartpole::testing::directory_listing(shards[1]), listing);
}

TEST(CampaignMerge, CompletenessIsCheckedByThePlannedKeys) {
  const std::vector<std::string> shards = three_shards("merge_partial_shard_");
  const MergeOutcome partial = merge_campaign_shards({shards[0], shards[2]}, fresh_directory("merge_partial").string());
  EXPECT_EQ(partial.expected, 48);
  EXPECT_EQ(partial.missing, 16);
  EXPECT_EQ(partial.first_missing, std::make_pair(1LL, std::string("base")));
  const MergeOutcome all = merge_campaign_shards(shards, fresh_directory("merge_all").string());
  EXPECT_EQ(all.missing, 0);
  EXPECT_EQ(all.added, 32);
}

}  // namespace
}  // namespace cartpole
