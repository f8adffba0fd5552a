// The campaign's results in an embedded SQLite database (DIR/campaign.sqlite): one row per run
// and configuration, committed on its own, so a killed campaign loses at most the runs in flight
// and never counts one twice. Table `runs`: run_index, configuration ("base" or "compare"), seed,
// one column per varied key ("vary.<key>": INTEGER or REAL for numbers, a list or mapping as its
// JSON text, other values as their YAML text), status, passed, wall_time_s, message, and one REAL
// column per registered metric ("metric.<name>"). Table `campaign`: key/value, with the resolved
// campaign text, its digest (which resuming and merging check) and the files its runs read with
// their SHA-256 ("input_files", to name the one that changed), and each axis's kind ("axis_kinds":
// grid, its distribution's name (uniform, normal, lognormal, choice, ...) or search, one a line).
// With a search axis, table `searches`: one row per grid point whose search has concluded (point,
// outcome, direction, the final bracket, boundary, runs used, message), written when it concludes.
//
// A database is data from outside: every open checks it whole, in one pass, before anything is
// read from it: its campaign table against the campaign text it keeps, and every row against that
// campaign's plan and criteria (run index within the plan, configuration, status, seed and varied
// values as the plan gives them, metrics numbers or NULL, `passed` as the criteria give it; a
// search probe's value as its point's earlier probes give it; each `searches` row as the point's
// probes give it). The
// first fault is a cartpole::Error naming the database, the row and what is wrong.
#pragma once

#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "cartpole/campaign/campaign_file.h"

struct sqlite3;

namespace cartpole {

// A search axis's state per grid point (src/campaign/search_axis.h, which callers include).
struct PointSearch;
struct SearchProbe;

struct RunRecord {
  long long index = 0;
  std::string configuration = "base";  // "base" or "compare"
  std::uint64_t seed = 0;
  std::vector<std::pair<std::string, std::string>> values;  // axis key, YAML text
  std::string status;
  bool passed = false;
  double wall_time = 0.0;  // s
  std::string message;
  std::vector<std::pair<std::string, std::optional<double>>> metrics;  // registry order

  bool operator==(const RunRecord& other) const;
};

class CampaignDatabase {
 public:
  // Opens DIR/campaign.sqlite, creating it for `campaign` if it does not exist. Throws
  // cartpole::Error if it holds a different campaign (another digest: another campaign text, or the
  // same text on a changed file its runs read, named), or is not a campaign database. A creation that
  // fails removes the file it began.
  static CampaignDatabase open_for(const Campaign& campaign, const std::string& directory);
  enum class Access { read, write };
  // Opens and checks an existing database. Access::read never writes, and also reads a database
  // on a read-only file system (SQLite's WAL needs a writable -shm file otherwise: it is opened
  // immutable there when no unfinished writes wait in its -wal file).
  static CampaignDatabase open_existing(const std::string& directory, Access access = Access::read);
  // The same for the database file `path` (a merge's temporary).
  static CampaignDatabase open_file(const std::string& path, Access access);
  ~CampaignDatabase();
  CampaignDatabase(CampaignDatabase&& other) noexcept;
  CampaignDatabase& operator=(CampaignDatabase&&) = delete;
  CampaignDatabase(const CampaignDatabase&) = delete;

  // Commits one row (its own transaction). A row already there with the same key is an error.
  void insert(const RunRecord& record);
  // With a search axis: the state of every grid point's search, from its rows (index: the point).
  std::vector<PointSearch> search_states() const;
  // The probes of every grid point, from its rows (index: the point).
  std::vector<std::vector<SearchProbe>> search_probes() const;
  // Writes the `searches` row of a concluded point (nothing if it has one; its own transaction).
  void record_search(long long point, const PointSearch& state);
  // Writes the `searches` row of every concluded point that has none yet; returns how many.
  long long record_concluded_searches();
  // The `searches` table: (point, state) of each row, checked against the rows as on opening.
  std::vector<std::pair<long long, PointSearch>> search_rows() const;
  // (run_index, configuration) of every committed row.
  std::set<std::pair<long long, std::string>> finished() const;
  // Every row, ordered by run_index then configuration, each checked as on opening.
  std::vector<RunRecord> records() const;
  // The campaign the database's own campaign table describes (read_resolved_campaign), whose
  // plan and criteria its rows are checked against.
  const Campaign& campaign() const { return campaign_; }
  std::string meta(const std::string& key) const;
  // A list-valued meta entry ("axes", "metrics", "pass_statuses", "pass_bounds"): one item a line.
  std::vector<std::string> meta_lines(const std::string& key) const;
  const std::string& path() const { return path_; }

  // Adds every row of `source` (same campaign digest) that this one lacks; a row present in both
  // must be identical (else cartpole::Error naming it). Returns the number of rows added.
  long long merge_from(const CampaignDatabase& source);
  // Writes a consistent copy of this database to the file `path` (SQLite's VACUUM INTO), which
  // must not exist yet.
  void copy_to_file(const std::string& path) const;
  // Closes the connection (SQLite checkpoints its WAL); the object is then unusable.
  void close();

 private:
  // The tables and the campaign's description, in one transaction.
  void create_tables(const Campaign& campaign);
  CampaignDatabase(sqlite3* db, std::string path);
  void execute(const std::string& sql) const;
  // The campaign table against the campaign text it keeps; sets campaign_, axis_keys_, metric_names_.
  void check_campaign_table();
  // Reads every row, checking each; `keep` false only checks.
  std::vector<RunRecord> read_rows(bool keep) const;
  // The searches table against the rows (campaign_search_table.cc).
  void check_search_rows() const;

  sqlite3* db_ = nullptr;
  std::string path_;
  std::vector<std::string> axis_keys_;
  std::vector<std::string> metric_names_;
  Campaign campaign_;
};

}  // namespace cartpole
