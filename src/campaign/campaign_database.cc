#include "src/campaign/campaign_database.h"

#include <sqlite3.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <map>
#include <sstream>

#include "cartpole/core/error.h"
#include "src/core/number_format.h"
#include "cartpole/core/name_lists.h"
#include "src/io/file_digest.h"
#include "cartpole/metrics/metric_registry.h"
#include "src/campaign/run_plan.h"
#include "src/campaign/run_verdict.h"
#include "src/campaign/campaign_search_table.h"
#include "src/campaign/search_axis.h"
#include "src/campaign/stored_axis_value.h"

namespace cartpole {
namespace fs = std::filesystem;
namespace {

constexpr const char* kFileName = "campaign.sqlite";
constexpr int kBusyTimeoutMs = 60'000;  // shards on a shared file system may hold the lock briefly
// The layout. 2: varied numbers stored as numbers (1, unrecorded: as text); 3: axis_kinds and
// the searches table.
constexpr const char* kFormat = "3";
constexpr const char* kDamaged = " (a damaged or foreign campaign database)";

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

sqlite3* open_connection(const std::string& path, const std::string& name, int flags) {
  sqlite3* db = nullptr;
  if (sqlite3_open_v2(name.c_str(), &db, flags, nullptr) != SQLITE_OK) {
    const std::string message = db ? sqlite3_errmsg(db) : "out of memory";
    sqlite3_close(db);
    throw Error(path + ": cannot open the campaign database: " + message);
  }
  sqlite3_busy_timeout(db, kBusyTimeoutMs);
  if ((flags & SQLITE_OPEN_READONLY) == 0) {
    sqlite3_exec(db, "PRAGMA synchronous=NORMAL", nullptr, nullptr, nullptr);  // see create_tables()
  }
  return db;
}

// A file: URI of `path`, every byte outside the unreserved set percent-escaped.
std::string file_uri(const std::string& path) {
  static const char* hex = "0123456789ABCDEF";
  std::string uri = "file:";
  for (const char c : fs::absolute(path).string()) {
    const auto u = static_cast<unsigned char>(c);
    if (std::isalnum(u) || c == '/' || c == '.' || c == '_' || c == '-' || c == '~') {
      uri += c;
    } else {
      uri += '%';
      uri += hex[u >> 4];
      uri += hex[u & 15];
    }
  }
  return uri;
}

// For reading: the file as it is where its directory can be written (SQLite then cleans up its
// -wal and -shm files on closing), else read-only, and immutable when SQLite could not make the
// -shm file WAL reading needs: only when no -wal file holds writes not yet in the database.
sqlite3* open_for_reading(const std::string& path) {
  const std::string directory = fs::path(path).parent_path().empty() ? "." : fs::path(path).parent_path().string();
  if (::access(directory.c_str(), W_OK) == 0 && ::access(path.c_str(), W_OK) == 0) {
    sqlite3* db = open_connection(path, path, SQLITE_OPEN_READWRITE);
    sqlite3_exec(db, "PRAGMA query_only=1", nullptr, nullptr, nullptr);
    return db;
  }
  std::error_code error;
  const auto wal_size = fs::file_size(path + "-wal", error);
  if (!error && wal_size > 0) {
    return open_connection(path, path, SQLITE_OPEN_READONLY);  // needs the -shm file: fails clearly if absent
  }
  return open_connection(path, file_uri(path) + "?immutable=1", SQLITE_OPEN_READONLY | SQLITE_OPEN_URI);
}

std::vector<std::string> metric_names() { return metric_registry().names(); }

std::string axis_kinds(const Campaign& campaign) {
  std::vector<std::string> kinds;
  for (const CampaignAxis& axis : campaign.axes) kinds.push_back(axis_kind_name(axis));
  return join(kinds, "\n");
}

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
      metric_names_(std::move(other.metric_names_)), campaign_(std::move(other.campaign_)) {
  other.db_ = nullptr;
}

CampaignDatabase::~CampaignDatabase() { sqlite3_close(db_); }

void CampaignDatabase::close() {
  sqlite3_close(db_);
  db_ = nullptr;
}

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
  CampaignDatabase db(open_connection(path, path, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE), path);
  // A database without tables is new, or one whose creation was cut short (the tables and the
  // campaign's description are made in one transaction): either way it is made here.
  bool has_tables = false;
  {
    Statement s(db.db_, "SELECT count(*) FROM sqlite_master", path);
    has_tables = s.step(path) && sqlite3_column_int64(s.get(), 0) > 0;
  }
  if (has_tables) {
    db.close();
    CampaignDatabase existing = open_existing(directory, Access::write);
    if (existing.meta("digest") == campaign.digest) return existing;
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
                base_overrides_difference(existing.meta("file"), existing.meta("resolved"), campaign, path) +
                "); use a new --out directory, or the same campaign file and --set to resume");
  }
  try {
    db.create_tables(campaign);
  } catch (const Error&) {
    // Nothing half-made stays behind to make the directory unusable.
    db.close();
    for (const char* suffix : {"", "-wal", "-shm", "-journal"}) fs::remove(path + suffix, error);
    throw;
  }
  db.campaign_ = campaign;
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
  // The varied columns have no declared type: a number is stored as the INTEGER or REAL it is
  // bound as, a list as its text (a TEXT column would turn numbers into text).
  std::string columns = "run_index INTEGER NOT NULL, configuration TEXT NOT NULL, seed INTEGER NOT NULL";
  for (const std::string& key : db.axis_keys_) columns += ", " + quoted("vary." + key);
  columns += ", status TEXT NOT NULL, passed INTEGER NOT NULL, wall_time_s REAL NOT NULL, message TEXT NOT NULL";
  for (const std::string& name : db.metric_names_) columns += ", " + quoted("metric." + name) + " REAL";
  db.execute("BEGIN; CREATE TABLE campaign (key TEXT PRIMARY KEY, value TEXT NOT NULL); CREATE TABLE runs (" +
             columns + ", PRIMARY KEY (run_index, configuration)); " + kCreateSearchesTable);
  const std::vector<std::pair<std::string, std::string>> meta = {
      {"name", campaign.name},
      {"file", fs::absolute(campaign.file).lexically_normal().string()},
      {"format", kFormat},
      {"digest", campaign.digest},      {"resolved", campaign.resolved_text},
      // The input files' digest, under the key's first name (it once covered the base alone).
      {"base_digest", campaign.inputs_digest}, {"input_files", campaign.input_files_json()},
      {"runs", std::to_string(campaign.runs())},
      {"description", campaign.description},
      {"compare", campaign.has_compare() ? "1" : "0"},
      {"pass_statuses", join(campaign.pass_statuses, "\n")},
      {"pass_bounds", encode_bounds(campaign.pass)},
      {"axes", join(db.axis_keys_, "\n")}, {"axis_kinds", axis_kinds(campaign)},
      {"metrics", join(db.metric_names_, "\n")}};
  for (const auto& [key, value] : meta) {
    Statement s(db.db_, "INSERT INTO campaign (key, value) VALUES (?, ?)", path);
    s.bind(1, key);
    s.bind(2, value);
    s.step(path);
  }
  db.execute("COMMIT");
}

CampaignDatabase CampaignDatabase::open_existing(const std::string& directory, Access access) {
  const std::string path = (fs::path(directory) / kFileName).string();
  std::error_code error;
  if (!fs::is_regular_file(path, error)) throw Error(directory + ": no campaign database (" + kFileName + ") here");
  return open_file(path, access);
}

CampaignDatabase CampaignDatabase::open_file(const std::string& path, Access access) {
  CampaignDatabase db(access == Access::read ? open_for_reading(path) : open_connection(path, path, SQLITE_OPEN_READWRITE),
                      path);
  try {
    const std::string digest = db.meta("digest");
    if (digest.empty()) throw Error("no digest");
  } catch (const Error&) {
    throw Error(path + ": not a cartpole campaign database");
  }
  db.check_campaign_table();
  (void)db.read_rows(false);
  db.check_search_rows();
  return db;
}

void CampaignDatabase::check_campaign_table() {
  const std::string format = meta("format");
  if (format.empty()) {
    throw Error(path_ + ": made by an earlier cartpole, which stored varied values as text and did not check its "
                "rows against the plan; rerun the campaign into a new --out directory");
  }
  if (format != kFormat) {
    throw Error(path_ + ": campaign table, format: expected " + kFormat + ", got '" + format.substr(0, 40) +
                "' (made by another version of cartpole?)");
  }
  const std::string resolved = meta("resolved");
  if (campaign_digest(resolved, meta("base_digest")) != meta("digest")) {
    throw Error(path_ + ": campaign table: the digest does not match the campaign text and input files' digest it keeps" +
                kDamaged);
  }
  try {
    campaign_ = read_resolved_campaign(resolved, path_ + ": campaign table, resolved");
  } catch (const Error& e) {
    throw Error(std::string(e.what()) + kDamaged);
  }
  campaign_.file = meta("file");
  campaign_.digest = meta("digest");
  campaign_.inputs_digest = meta("base_digest");
  campaign_.resolved_text = resolved;
  auto require = [&](const std::string& key, const std::string& found, const std::string& expected) {
    if (found != expected) {
      throw Error(path_ + ": campaign table, " + key + ": '" + found.substr(0, 80) + "', but the campaign text it " +
                  "keeps gives '" + expected.substr(0, 80) + "'" + kDamaged);
    }
  };
  require("runs", meta("runs"), std::to_string(campaign_.runs()));
  require("compare", meta("compare"), campaign_.has_compare() ? "1" : "0");
  std::vector<std::string> keys;
  for (const CampaignAxis& axis : campaign_.axes) keys.push_back(axis.key);
  require("axes", meta("axes"), join(keys, "\n"));
  require("axis_kinds", meta("axis_kinds"), axis_kinds(campaign_));
  require("pass_statuses", meta("pass_statuses"), join(campaign_.pass_statuses, "\n"));
  require("pass_bounds", meta("pass_bounds"), encode_bounds(campaign_.pass));
  axis_keys_ = keys;
  metric_names_ = meta_lines("metrics");
  for (const MetricBound& bound : campaign_.pass) {
    if (std::find(metric_names_.begin(), metric_names_.end(), bound.metric) == metric_names_.end()) {
      throw Error(path_ + ": campaign table, metrics: no column for '" + bound.metric + "', which the pass criteria "
                  "bound" + kDamaged);
    }
  }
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
    bind_axis_value(s.get(), i++, stored_axis_value(value));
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

std::vector<RunRecord> CampaignDatabase::records() const { return read_rows(true); }

std::vector<RunRecord> CampaignDatabase::read_rows(bool keep) const {
  std::string names = "run_index, configuration, seed";
  for (const std::string& key : axis_keys_) names += ", " + quoted("vary." + key);
  names += ", status, passed, wall_time_s, message";
  for (const std::string& name : metric_names_) names += ", " + quoted("metric." + name);
  Statement s(db_, "SELECT " + names + " FROM runs ORDER BY run_index, configuration", path_);
  sqlite3_stmt* row = s.get();
  const std::vector<std::string>& statuses = recorded_run_statuses();
  const long long planned = campaign_.runs();
  // Stored forms of list and mapping values, which take a YAML parse: a grid repeats them.
  std::map<std::string, StoredAxisValue> stored_lists;
  std::vector<RunRecord> records;
  std::pair<long long, std::string> previous{-1, ""};
  const CampaignAxis* search = campaign_.search_axis();
  SearchSequence search_rows(search != nullptr ? *search : CampaignAxis{});
  while (s.step(path_)) {
    RunRecord r;
    int c = 0;
    std::string where = "a row";
    auto fail = [&](const std::string& what) { throw Error(path_ + ": " + where + ": " + what + kDamaged); };
    auto is_number = [&](int column) {
      const int type = sqlite3_column_type(row, column);
      return type == SQLITE_INTEGER || type == SQLITE_FLOAT;
    };
    if (sqlite3_column_type(row, c) != SQLITE_INTEGER) fail("run_index is not an integer ('" + s.text(c) + "')");
    r.index = sqlite3_column_int64(row, c++);
    if (sqlite3_column_type(row, c) != SQLITE_TEXT) fail("configuration is not text");
    r.configuration = s.text(c++);
    where = "run " + std::to_string(r.index) + " (" + r.configuration.substr(0, 40) + ")";
    if (r.index < 0 || r.index >= planned) {
      fail("run index outside the plan (runs 0 to " + std::to_string(planned - 1) + ")");
    }
    if (r.configuration != "base" && r.configuration != "compare") {
      fail("unknown configuration '" + r.configuration.substr(0, 40) + "' (expected base or compare)");
    }
    if (r.configuration == "compare" && !campaign_.has_compare()) {
      fail("configuration compare, but the campaign has no compare");
    }
    if (previous == std::make_pair(r.index, r.configuration)) fail("appears twice");
    previous = {r.index, r.configuration};
    std::string search_value;  // what this probe's value must be, from its point's earlier probes
    if (search != nullptr) {
      const std::string problem = search_rows.expect(r.index, search_value);
      if (!problem.empty()) fail(problem);
    }
    const PlannedRun plan = plan_run(campaign_, r.index, search_value);
    if (sqlite3_column_type(row, c) != SQLITE_INTEGER) fail("seed is not an integer");
    r.seed = static_cast<std::uint64_t>(sqlite3_column_int64(row, c++));
    if (r.seed != plan.seed) {
      fail("seed " + std::to_string(r.seed) + ", but the plan gives " + std::to_string(plan.seed));
    }
    for (size_t a = 0; a < axis_keys_.size(); ++a, ++c) {
      const std::string& planned_text = plan.values[a].second;
      StoredAxisValue expected;
      if (!planned_text.empty() && (planned_text.front() == '[' || planned_text.front() == '{')) {
        auto found = stored_lists.find(planned_text);
        if (found == stored_lists.end()) found = stored_lists.emplace(planned_text, stored_axis_value(planned_text)).first;
        expected = found->second;
      } else {
        expected = stored_axis_value(planned_text);
      }
      bool ok = false;
      const StoredAxisValue stored = read_axis_value(row, c, ok);
      if (!ok || !(stored == expected)) {
        fail("vary." + axis_keys_[a] + " is " + (ok ? stored.description() : std::string("NULL or a blob")) +
             ", but the plan gives " + expected.description());
      }
    }
    r.values = plan.values;
    if (sqlite3_column_type(row, c) != SQLITE_TEXT) fail("status is not text");
    r.status = s.text(c++);
    if (std::find(statuses.begin(), statuses.end(), r.status) == statuses.end()) {
      fail("unknown status '" + r.status.substr(0, 40) + "' (a row holds one of: " + join(statuses) + ")");
    }
    if (sqlite3_column_type(row, c) != SQLITE_INTEGER || (sqlite3_column_int64(row, c) != 0 && sqlite3_column_int64(row, c) != 1)) {
      fail("passed is not 0 or 1 ('" + s.text(c) + "')");
    }
    r.passed = sqlite3_column_int64(row, c++) != 0;
    if (!is_number(c)) fail("wall_time_s is not a number ('" + s.text(c).substr(0, 40) + "')");
    r.wall_time = sqlite3_column_double(row, c++);
    if (sqlite3_column_type(row, c) != SQLITE_TEXT) fail("message is not text");
    r.message = s.text(c++);
    for (const std::string& name : metric_names_) {
      const bool null = sqlite3_column_type(row, c) == SQLITE_NULL;
      if (!null && !is_number(c)) fail("metric." + name + " is not a number ('" + s.text(c).substr(0, 40) + "')");
      r.metrics.emplace_back(name, null ? std::nullopt : std::optional<double>(sqlite3_column_double(row, c)));
      ++c;
    }
    if (meets_pass_criteria(campaign_, r.status, r.metrics) != r.passed) {
      fail(std::string("passed is ") + (r.passed ? "1" : "0") + ", but the campaign's criteria give " +
           (r.passed ? "0" : "1") + " for its status and metrics");
    }
    if (search != nullptr) search_rows.add(r.index, {search_value, r.passed, r.status});
    if (keep) records.push_back(std::move(r));
  }
  return records;
}

void CampaignDatabase::copy_to_file(const std::string& path) const {
  std::error_code error;
  if (fs::exists(path, error)) throw Error(path + ": already exists");
  // VACUUM INTO writes only the new file; query_only (of a connection opened for reading) refuses
  // it all the same.
  const bool query_only = sqlite3_exec(db_, "PRAGMA query_only", nullptr, nullptr, nullptr) == SQLITE_OK;
  execute("PRAGMA query_only=0");
  Statement s(db_, "VACUUM INTO ?", path_);
  s.bind(1, path);
  s.step(path_);
  if (query_only) execute("PRAGMA query_only=1");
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
    record_concluded_searches();
    execute("COMMIT");
  } catch (...) {
    execute("ROLLBACK");
    throw;
  }
  return added;
}

}  // namespace cartpole
