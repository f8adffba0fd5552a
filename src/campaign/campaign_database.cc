#include "cartpole/campaign/campaign_database.h"

#include <sqlite3.h>

#include <filesystem>
#include <map>
#include <sstream>

#include "cartpole/core/error.h"
#include "cartpole/core/number_format.h"
#include "cartpole/core/text.h"
#include "cartpole/metrics/metric_registry.h"

namespace cartpole {
namespace fs = std::filesystem;
namespace {

constexpr const char* kFileName = "campaign.sqlite";
constexpr int kBusyTimeoutMs = 60'000;  // shards on a shared file system may hold the lock briefly

std::string quoted(const std::string& identifier) {
  std::string q = "\"";
  for (const char c : identifier) {
    if (c == '"') q += '"';
    q += c;
  }
  return q + "\"";
}

// Prepared statement with its finalizer.
class Statement {
 public:
  Statement(sqlite3* db, const std::string& sql, const std::string& path) : db_(db) {
    if (sqlite3_prepare_v2(db, sql.c_str(), -1, &statement_, nullptr) != SQLITE_OK) {
      throw Error(path + ": SQLite: " + sqlite3_errmsg(db) + " (in: " + sql.substr(0, 120) + ")");
    }
  }
  ~Statement() { sqlite3_finalize(statement_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;
  sqlite3_stmt* get() const { return statement_; }
  void bind(int i, const std::string& text) { sqlite3_bind_text(statement_, i, text.c_str(), -1, SQLITE_TRANSIENT); }
  void bind(int i, long long value) { sqlite3_bind_int64(statement_, i, value); }
  void bind(int i, double value) { sqlite3_bind_double(statement_, i, value); }
  void bind_null(int i) { sqlite3_bind_null(statement_, i); }
  bool step(const std::string& path) {
    const int rc = sqlite3_step(statement_);
    if (rc == SQLITE_ROW) return true;
    if (rc == SQLITE_DONE) return false;
    throw Error(path + ": SQLite: " + sqlite3_errmsg(db_));
  }
  std::string text(int column) const {
    const unsigned char* t = sqlite3_column_text(statement_, column);
    return t ? reinterpret_cast<const char*>(t) : "";
  }

 private:
  sqlite3* db_;
  sqlite3_stmt* statement_ = nullptr;
};

sqlite3* open_file(const std::string& path, int flags) {
  sqlite3* db = nullptr;
  if (sqlite3_open_v2(path.c_str(), &db, flags, nullptr) != SQLITE_OK) {
    const std::string message = db ? sqlite3_errmsg(db) : "out of memory";
    sqlite3_close(db);
    throw Error(path + ": cannot open the campaign database: " + message);
  }
  sqlite3_busy_timeout(db, kBusyTimeoutMs);
  sqlite3_exec(db, "PRAGMA synchronous=NORMAL", nullptr, nullptr, nullptr);  // see open_for()
  return db;
}

std::vector<std::string> metric_names() { return metric_registry().names(); }

// One bound a line: "metric<TAB>min<TAB>max", an empty field for a missing side.
std::string encode_bounds(const std::vector<MetricBound>& bounds) {
  std::string text;
  for (const MetricBound& b : bounds) {
    if (!text.empty()) text += '\n';
    text += b.metric + '\t' + (b.min ? format_double(*b.min) : "") + '\t' + (b.max ? format_double(*b.max) : "");
  }
  return text;
}

}  // namespace

bool RunRecord::operator==(const RunRecord& o) const {
  return index == o.index && configuration == o.configuration && seed == o.seed && values == o.values &&
         status == o.status && passed == o.passed && message == o.message && metrics == o.metrics;
  // wall_time is a measurement of the machine, not a result: merged rows may differ in it.
}

CampaignDatabase::CampaignDatabase(sqlite3* db, std::string path) : db_(db), path_(std::move(path)) {}

CampaignDatabase::CampaignDatabase(CampaignDatabase&& other) noexcept
    : db_(other.db_), path_(std::move(other.path_)), axis_keys_(std::move(other.axis_keys_)),
      metric_names_(std::move(other.metric_names_)) {
  other.db_ = nullptr;
}

CampaignDatabase::~CampaignDatabase() { sqlite3_close(db_); }

void CampaignDatabase::execute(const std::string& sql) const {
  char* message = nullptr;
  if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &message) != SQLITE_OK) {
    const std::string text = message ? message : "unknown error";
    sqlite3_free(message);
    throw Error(path_ + ": SQLite: " + text);
  }
}

std::string CampaignDatabase::meta(const std::string& key) const {
  Statement s(db_, "SELECT value FROM campaign WHERE key = ?", path_);
  s.bind(1, key);
  return s.step(path_) ? s.text(0) : "";
}

std::vector<std::string> CampaignDatabase::meta_lines(const std::string& key) const {
  std::vector<std::string> lines;
  std::istringstream in(meta(key));
  for (std::string line; std::getline(in, line);) {
    if (!line.empty()) lines.push_back(line);
  }
  return lines;
}

CampaignDatabase CampaignDatabase::open_for(const Campaign& campaign, const std::string& directory) {
  std::error_code error;
  fs::create_directories(directory, error);
  if (error) throw Error(directory + ": cannot create the campaign directory: " + error.message());
  const std::string path = (fs::path(directory) / kFileName).string();
  CampaignDatabase db(open_file(path, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE), path);
  // A database without tables is new, or one whose creation was cut short (the tables and the
  // campaign's description are made in one transaction): either way it is made here.
  bool has_tables = false;
  {
    Statement s(db.db_, "SELECT count(*) FROM sqlite_master", path);
    has_tables = s.step(path) && sqlite3_column_int64(s.get(), 0) > 0;
  }
  if (has_tables) {
    CampaignDatabase existing = open_existing(directory);
    if (existing.meta("digest") == campaign.digest) return existing;
    if (existing.meta("resolved") == campaign.resolved_text && existing.meta("base_digest").empty()) {
      throw Error(path + ": holds this campaign as an earlier cartpole made it, without a digest of its base "
                  "scenario, so a resume cannot tell whether the base has changed; use a new --out directory");
    }
    if (existing.meta("resolved") == campaign.resolved_text) {
      // Which file: one of those the runs read (the base, a model, a plugin named anywhere).
      const std::string recorded = existing.meta("input_files");
      const std::string changed = recorded.empty() ? std::string() : changed_input_file(campaign, recorded);
      throw Error(path + ": holds this campaign as it was on other input files: " +
                  (changed.empty() ? campaign.base + " or a file its runs read has changed" : changed) +
                  " since the database was made, so its rows were made with what is no longer there; use a new "
                  "--out directory (or restore the file to resume)");
    }
    throw Error(path + ": holds another campaign ('" + existing.meta("name") + "', from " + existing.meta("file") +
                "); use a new --out directory, or the same campaign file to resume");
  }
  try {
    db.create_tables(campaign);
  } catch (const Error&) {
    // Nothing half-made stays behind to make the directory unusable.
    sqlite3_close(db.db_);
    db.db_ = nullptr;
    for (const char* suffix : {"", "-wal", "-shm", "-journal"}) fs::remove(path + suffix, error);
    throw;
  }
  return db;
}

void CampaignDatabase::create_tables(const Campaign& campaign) {
  const std::string& path = path_;
  CampaignDatabase& db = *this;
  // WAL with synchronous=NORMAL: a committed row survives the process being killed at any point;
  // only an operating-system crash or power loss can lose the last rows (not their consistency).
  // FULL would flush the disk once per run, a quarter of a closed-form run's time.
  db.execute("PRAGMA journal_mode=WAL");
  for (const CampaignAxis& axis : campaign.axes) db.axis_keys_.push_back(axis.key);
  db.metric_names_ = metric_names();
  std::string columns = "run_index INTEGER NOT NULL, configuration TEXT NOT NULL, seed INTEGER NOT NULL";
  for (const std::string& key : db.axis_keys_) columns += ", " + quoted("vary." + key) + " TEXT";
  columns += ", status TEXT NOT NULL, passed INTEGER NOT NULL, wall_time_s REAL NOT NULL, message TEXT NOT NULL";
  for (const std::string& name : db.metric_names_) columns += ", " + quoted("metric." + name) + " REAL";
  db.execute("BEGIN; CREATE TABLE campaign (key TEXT PRIMARY KEY, value TEXT NOT NULL); CREATE TABLE runs (" +
             columns + ", PRIMARY KEY (run_index, configuration));");
  const std::vector<std::pair<std::string, std::string>> meta = {
      {"name", campaign.name},
      {"file", fs::absolute(campaign.file).lexically_normal().string()},
      {"digest", campaign.digest},      {"resolved", campaign.resolved_text},
      {"base_digest", campaign.inputs_digest}, {"input_files", campaign.input_files_json()},
      {"runs", std::to_string(campaign.runs())},
      {"description", campaign.description},
      {"compare", campaign.has_compare() ? "1" : "0"},
      {"pass_statuses", join(campaign.pass_statuses, "\n")},
      {"pass_bounds", encode_bounds(campaign.pass)},
      {"axes", join(db.axis_keys_, "\n")}, {"metrics", join(db.metric_names_, "\n")}};
  for (const auto& [key, value] : meta) {
    Statement s(db.db_, "INSERT INTO campaign (key, value) VALUES (?, ?)", path);
    s.bind(1, key);
    s.bind(2, value);
    s.step(path);
  }
  db.execute("COMMIT");
}

CampaignDatabase CampaignDatabase::open_existing(const std::string& directory) {
  const std::string path = (fs::path(directory) / kFileName).string();
  if (!fs::is_regular_file(path)) throw Error(directory + ": no campaign database (" + kFileName + ") here");
  CampaignDatabase db(open_file(path, SQLITE_OPEN_READWRITE), path);
  try {
    const std::string digest = db.meta("digest");
    if (digest.empty()) throw Error("no digest");
  } catch (const Error&) {
    throw Error(path + ": not a cartpole campaign database");
  }
  db.axis_keys_ = db.meta_lines("axes");
  db.metric_names_ = db.meta_lines("metrics");
  return db;
}

void CampaignDatabase::insert(const RunRecord& r) {
  std::string names = "run_index, configuration, seed", marks = "?, ?, ?";
  for (const std::string& key : axis_keys_) names += ", " + quoted("vary." + key), marks += ", ?";
  names += ", status, passed, wall_time_s, message", marks += ", ?, ?, ?, ?";
  for (const std::string& name : metric_names_) names += ", " + quoted("metric." + name), marks += ", ?";
  Statement s(db_, "INSERT INTO runs (" + names + ") VALUES (" + marks + ")", path_);
  int i = 1;
  s.bind(i++, r.index);
  s.bind(i++, r.configuration);
  s.bind(i++, static_cast<long long>(r.seed));
  for (const std::string& key : axis_keys_) {
    std::string value;
    for (const auto& [k, v] : r.values) {
      if (k == key) value = v;
    }
    s.bind(i++, value);
  }
  s.bind(i++, r.status);
  s.bind(i++, static_cast<long long>(r.passed ? 1 : 0));
  s.bind(i++, r.wall_time);
  s.bind(i++, r.message);
  for (const std::string& name : metric_names_) {
    std::optional<double> value;
    for (const auto& [n, v] : r.metrics) {
      if (n == name) value = v;
    }
    if (value) s.bind(i++, *value); else s.bind_null(i++);
  }
  s.step(path_);  // one statement outside a transaction: SQLite commits it atomically
}

std::set<std::pair<long long, std::string>> CampaignDatabase::finished() const {
  std::set<std::pair<long long, std::string>> keys;
  Statement s(db_, "SELECT run_index, configuration FROM runs", path_);
  while (s.step(path_)) keys.emplace(sqlite3_column_int64(s.get(), 0), s.text(1));
  return keys;
}

std::vector<RunRecord> CampaignDatabase::records() const {
  std::string names = "run_index, configuration, seed";
  for (const std::string& key : axis_keys_) names += ", " + quoted("vary." + key);
  names += ", status, passed, wall_time_s, message";
  for (const std::string& name : metric_names_) names += ", " + quoted("metric." + name);
  Statement s(db_, "SELECT " + names + " FROM runs ORDER BY run_index, configuration", path_);
  std::vector<RunRecord> records;
  while (s.step(path_)) {
    RunRecord r;
    int c = 0;
    r.index = sqlite3_column_int64(s.get(), c++);
    r.configuration = s.text(c++);
    r.seed = static_cast<std::uint64_t>(sqlite3_column_int64(s.get(), c++));
    for (const std::string& key : axis_keys_) r.values.emplace_back(key, s.text(c++));
    r.status = s.text(c++);
    r.passed = sqlite3_column_int64(s.get(), c++) != 0;
    r.wall_time = sqlite3_column_double(s.get(), c++);
    r.message = s.text(c++);
    for (const std::string& name : metric_names_) {
      const bool null = sqlite3_column_type(s.get(), c) == SQLITE_NULL;
      r.metrics.emplace_back(name, null ? std::nullopt : std::optional<double>(sqlite3_column_double(s.get(), c)));
      ++c;
    }
    records.push_back(std::move(r));
  }
  return records;
}

void CampaignDatabase::copy_to(const std::string& directory) const {
  std::error_code error;
  fs::create_directories(directory, error);
  if (error) throw Error(directory + ": cannot create the campaign directory: " + error.message());
  const std::string target = (fs::path(directory) / kFileName).string();
  if (fs::exists(target)) throw Error(target + ": already exists");
  Statement s(db_, "VACUUM INTO ?", path_);
  s.bind(1, target);
  s.step(path_);
}

long long CampaignDatabase::merge_from(const CampaignDatabase& source) {
  if (source.meta("digest") != meta("digest")) {
    throw Error(source.path() + ": holds another campaign than " + path_ + " ('" + source.meta("name") + "' vs '" +
                meta("name") + "'): only shards of one campaign merge");
  }
  std::map<std::pair<long long, std::string>, RunRecord> mine;
  for (RunRecord& r : records()) mine.emplace(std::make_pair(r.index, r.configuration), std::move(r));
  long long added = 0;
  execute("BEGIN");
  try {
    for (const RunRecord& r : source.records()) {
      const auto found = mine.find({r.index, r.configuration});
      if (found == mine.end()) {
        insert(r);
        ++added;
      } else if (!(found->second == r)) {
        throw Error(source.path() + ": run " + std::to_string(r.index) + " (" + r.configuration +
                    ") differs from the same run in " + path_ + ": the shards did not run the same code or inputs");
      }
    }
    execute("COMMIT");
  } catch (...) {
    execute("ROLLBACK");
    throw;
  }
  return added;
}

}  // namespace cartpole
