#include "src/campaign/campaign_merge.h"

#include <filesystem>
#include <set>

#include "src/campaign/campaign_database.h"
#include "cartpole/core/error.h"
#include "src/io/atomic_file.h"
#include "src/io/directory_lock.h"
#include "src/campaign/search_axis.h"

namespace cartpole {
namespace fs = std::filesystem;
namespace {

constexpr const char* kSqliteSuffixes[] = {"-journal", "-wal", "-shm"};

// The merge's temporary database and SQLite's files beside it, removed unless it was moved into place.
class TemporaryDatabase {
 public:
  explicit TemporaryDatabase(std::string path) : path_(std::move(path)) { remove_all(); }
  ~TemporaryDatabase() {
    if (!kept_) remove_all();
  }
  TemporaryDatabase(const TemporaryDatabase&) = delete;
  TemporaryDatabase& operator=(const TemporaryDatabase&) = delete;
  const std::string& path() const { return path_; }
  void keep() { kept_ = true; }

 private:
  void remove_all() const {
    std::error_code ignored;
    fs::remove(path_, ignored);
    for (const char* suffix : kSqliteSuffixes) fs::remove(path_ + suffix, ignored);
  }
  std::string path_;
  bool kept_ = false;
};

}  // namespace

bool same_file_system_entry(const std::string& a, const std::string& b) {
  std::error_code error;
  if (fs::exists(a, error) && fs::exists(b, error)) return fs::equivalent(a, b, error) && !error;
  const fs::path ca = fs::weakly_canonical(fs::absolute(a), error);
  const fs::path cb = fs::weakly_canonical(fs::absolute(b), error);
  return !error && ca == cb;
}

void require_not_a_run_directory(const std::string& option, const std::string& directory) {
  for (const char* file : {"run.json", "telemetry.csv", "metrics.json", "scenario.yaml"}) {
    std::error_code error;
    if (fs::exists(fs::path(directory) / file, error)) {
      throw Error(option + " " + directory + ": holds the outputs of a cartpole run (" + file +
                  "); a campaign's files would mix with them: use another directory");
    }
  }
}

MergeOutcome merge_campaign_shards(const std::vector<std::string>& shard_directories, const std::string& out_directory) {
  for (const std::string& shard : shard_directories) {
    if (same_file_system_entry(shard, out_directory)) {
      throw Error("--out " + out_directory + ": is the shard directory " + shard +
                  "; a merge never rewrites one of its inputs: merge into another directory");
    }
  }
  require_not_a_run_directory("--out", out_directory);
  // Every input is opened and checked (one campaign) before anything is written.
  std::vector<CampaignDatabase> sources;
  for (const std::string& shard : shard_directories) {
    sources.push_back(CampaignDatabase::open_existing(shard));
    if (sources.back().meta("digest") != sources.front().meta("digest")) {
      throw Error(sources.back().path() + ": holds another campaign than " + sources.front().path() + " ('" +
                  sources.back().meta("name") + "' vs '" + sources.front().meta("name") +
                  "'): only shards of one campaign merge");
    }
  }
  const DirectoryLock lock(out_directory, "cartpole campaign merge");
  remove_stale_temporaries(out_directory);  // a merge killed before: its temporary database
  const std::string target = (fs::path(out_directory) / "campaign.sqlite").string();
  for (const CampaignDatabase& source : sources) {
    if (same_file_system_entry(source.path(), target)) {
      throw Error("--out " + out_directory + ": its campaign.sqlite is the database of shard " + source.path() +
                  " (a link); a merge never rewrites one of its inputs: merge into another directory");
    }
  }
  TemporaryDatabase temporary(temporary_path(target));
  std::error_code absent;
  if (fs::exists(target, absent)) {
    const CampaignDatabase existing = CampaignDatabase::open_existing(out_directory);
    if (existing.meta("digest") != sources.front().meta("digest")) {
      throw Error(existing.path() + ": holds another campaign ('" + existing.meta("name") + "') than the shards ('" +
                  sources.front().meta("name") + "')");
    }
    existing.copy_to_file(temporary.path());
  } else {
    sources.front().copy_to_file(temporary.path());
  }
  MergeOutcome outcome;
  outcome.path = target;
  {
    CampaignDatabase merged = CampaignDatabase::open_file(temporary.path(), CampaignDatabase::Access::write);
    for (const CampaignDatabase& source : sources) outcome.added += merged.merge_from(source);
    // Completeness by the keys the plan expects, not by counting rows.
    const Campaign& campaign = merged.campaign();
    const std::set<std::pair<long long, std::string>> rows = merged.finished();
    // A search's point is complete when its probes concluded it: the slots it did not need are
    // never run. Expected: the probes a concluded point took, one more than there are otherwise.
    const std::vector<PointSearch> searches = merged.search_states();
    for (size_t point = 0; point < searches.size(); ++point) {
      const PointSearch& s = searches[point];
      outcome.expected += s.concluded() ? s.runs_used : s.runs_used + 1;
      if (!s.concluded() && outcome.missing++ == 0) {
        outcome.first_missing = {static_cast<long long>(point) * campaign.runs_per_point() + s.runs_used, "base"};
      }
    }
    for (long long i = 0; searches.empty() && i < campaign.runs(); ++i) {
      for (const char* configuration : {"base", "compare"}) {
        if (std::string(configuration) == "compare" && !campaign.has_compare()) continue;
        ++outcome.expected;
        if (rows.count({i, configuration}) == 0) {
          if (outcome.missing++ == 0) outcome.first_missing = {i, configuration};
        }
      }
    }
    merged.close();  // SQLite checkpoints its WAL into the file
  }
  for (const char* suffix : kSqliteSuffixes) {
    std::error_code error;
    if (fs::exists(temporary.path() + suffix, error) && fs::file_size(temporary.path() + suffix, error) > 0) {
      throw Error(temporary.path() + suffix + ": SQLite left unfinished writes beside the merged database");
    }
  }
  // The target's own WAL files (its writes are in the copy) would be replayed onto the new file.
  for (const char* suffix : kSqliteSuffixes) {
    std::error_code ignored;
    fs::remove(target + suffix, ignored);
  }
  std::error_code error;
  fs::rename(temporary.path(), target, error);
  if (error) throw Error(target + ": cannot move the merged database into place: " + error.message());
  temporary.keep();
  return outcome;
}

}  // namespace cartpole
