// CampaignDatabase's search results: each grid point's search state derived from its probe rows,
// and the `searches` table that records the concluded ones (checked against the rows on open).
#include "src/campaign/campaign_search_table.h"

#include <sqlite3.h>

#include <map>

#include "src/campaign/campaign_database.h"
#include "cartpole/core/error.h"
#include "src/core/number_format.h"
#include "src/campaign/search_axis.h"

namespace cartpole {

const char* const kCreateSearchesTable =
    "CREATE TABLE searches (point INTEGER PRIMARY KEY, outcome TEXT NOT NULL, direction TEXT NOT NULL, "
    "lower REAL, upper REAL, boundary REAL, runs_used INTEGER NOT NULL, message TEXT NOT NULL);";

namespace {

constexpr const char* kDamaged = " (a damaged or foreign campaign database)";

std::string direction_of(const PointSearch& s) {
  if (s.outcome != SearchOutcome::found) return "";
  return s.low_passes ? "passes below" : "passes above";
}

class Query {
 public:
  Query(sqlite3* db, const std::string& sql, const std::string& path) : db_(db), path_(path) {
    if (sqlite3_prepare_v2(db, sql.c_str(), -1, &statement_, nullptr) != SQLITE_OK) {
      throw Error(path + ": SQLite: " + sqlite3_errmsg(db) + " (in: " + sql.substr(0, 120) + ")");
    }
  }
  ~Query() { sqlite3_finalize(statement_); }
  Query(const Query&) = delete;
  Query& operator=(const Query&) = delete;
  sqlite3_stmt* get() const { return statement_; }
  bool step() {
    const int rc = sqlite3_step(statement_);
    if (rc == SQLITE_ROW) return true;
    if (rc == SQLITE_DONE) return false;
    throw Error(path_ + ": SQLite: " + sqlite3_errmsg(db_));
  }
  std::string text(int column) const {
    const unsigned char* t = sqlite3_column_text(statement_, column);
    return t ? reinterpret_cast<const char*>(t) : "";
  }

 private:
  sqlite3* db_;
  std::string path_;
  sqlite3_stmt* statement_ = nullptr;
};

}  // namespace

std::vector<std::vector<SearchProbe>> CampaignDatabase::search_probes() const {
  const CampaignAxis* search = campaign_.search_axis();
  if (search == nullptr) return {};
  std::vector<std::vector<SearchProbe>> probes(static_cast<size_t>(campaign_.grid_points()));
  const long long slots = campaign_.runs_per_point();
  size_t column = 0;
  while (column < campaign_.axes.size() && &campaign_.axes[column] != search) ++column;
  // records() is checked and in run-index order: each point's probes in order, without gaps.
  for (const RunRecord& r : records()) {
    probes[static_cast<size_t>(r.index / slots)].push_back({r.values[column].second, r.passed, r.status});
  }
  return probes;
}

std::vector<PointSearch> CampaignDatabase::search_states() const {
  std::vector<PointSearch> states;
  const CampaignAxis* search = campaign_.search_axis();
  if (search == nullptr) return states;
  for (const std::vector<SearchProbe>& probes : search_probes()) states.push_back(search_point(*search, probes));
  return states;
}

std::vector<std::pair<long long, PointSearch>> CampaignDatabase::search_rows() const {
  std::vector<std::pair<long long, PointSearch>> rows;
  Query q(db_, "SELECT point, outcome, direction, lower, upper, runs_used, message FROM searches ORDER BY point",
          path_);
  while (q.step()) {
    sqlite3_stmt* row = q.get();
    PointSearch s;
    const long long point = sqlite3_column_int64(row, 0);
    const std::string outcome = q.text(1);
    for (const SearchOutcome o : {SearchOutcome::found, SearchOutcome::both_pass, SearchOutcome::both_fail,
                                  SearchOutcome::not_monotone}) {
      if (to_string(o) == outcome) s.outcome = o;
    }
    s.low_passes = q.text(2) != "passes above";
    s.lower = sqlite3_column_double(row, 3);
    s.upper = sqlite3_column_double(row, 4);
    s.runs_used = sqlite3_column_int64(row, 5);
    s.message = q.text(6);
    rows.emplace_back(point, s);
  }
  return rows;
}

void CampaignDatabase::check_search_rows() const {
  const std::vector<PointSearch> states = search_states();
  Query q(db_, "SELECT point, outcome, direction, lower, upper, boundary, runs_used, message FROM searches ORDER BY point",
          path_);
  while (q.step()) {
    sqlite3_stmt* row = q.get();
    const std::string where = path_ + ": searches, point " + q.text(0).substr(0, 40) + ": ";
    if (sqlite3_column_type(row, 0) != SQLITE_INTEGER || sqlite3_column_int64(row, 0) < 0 ||
        sqlite3_column_int64(row, 0) >= static_cast<long long>(states.size())) {
      throw Error(where + "not a grid point of the campaign (" + std::to_string(states.size()) + " points with a search)" +
                  kDamaged);
    }
    const PointSearch& s = states[static_cast<size_t>(sqlite3_column_int64(row, 0))];
    if (!s.concluded()) throw Error(where + "a result, but the point's probe rows have not concluded its search" + kDamaged);
    const bool found = s.outcome == SearchOutcome::found;
    const auto real_is = [&](int column, double value) {
      return found ? sqlite3_column_type(row, column) == SQLITE_FLOAT && sqlite3_column_double(row, column) == value
                   : sqlite3_column_type(row, column) == SQLITE_NULL;
    };
    if (q.text(1) != to_string(s.outcome) || q.text(2) != direction_of(s) || !real_is(3, s.lower) ||
        !real_is(4, s.upper) || !real_is(5, s.boundary()) || sqlite3_column_type(row, 6) != SQLITE_INTEGER ||
        sqlite3_column_int64(row, 6) != s.runs_used || q.text(7) != s.message) {
      throw Error(where + "'" + q.text(1).substr(0, 40) + "' after " + q.text(6).substr(0, 20) +
                  " runs, but the point's probe rows give " + to_string(s.outcome) + " after " +
                  std::to_string(s.runs_used) + " runs" + (found ? " (boundary " + format_double(s.boundary()) + ")" : "") +
                  kDamaged);
    }
  }
}

void CampaignDatabase::record_search(long long point, const PointSearch& s) {
  if (!s.concluded()) return;
  // OR IGNORE: a resume or a merge may record a point that is there already (the same result:
  // both are derived from the same rows, which the open checked).
  Query q(db_, "INSERT OR IGNORE INTO searches (point, outcome, direction, lower, upper, boundary, runs_used, message) "
               "VALUES (?, ?, ?, ?, ?, ?, ?, ?)", path_);
  sqlite3_stmt* st = q.get();
  sqlite3_bind_int64(st, 1, point);
  const std::string outcome = to_string(s.outcome), direction = direction_of(s);
  sqlite3_bind_text(st, 2, outcome.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_text(st, 3, direction.c_str(), -1, SQLITE_TRANSIENT);
  if (s.outcome == SearchOutcome::found) {
    sqlite3_bind_double(st, 4, s.lower);
    sqlite3_bind_double(st, 5, s.upper);
    sqlite3_bind_double(st, 6, s.boundary());
  }  // else NULL
  sqlite3_bind_int64(st, 7, s.runs_used);
  sqlite3_bind_text(st, 8, s.message.c_str(), -1, SQLITE_TRANSIENT);
  q.step();
}

long long CampaignDatabase::record_concluded_searches() {
  const std::vector<PointSearch> states = search_states();
  std::map<long long, bool> recorded;
  for (const auto& [point, state] : search_rows()) recorded[point] = true;
  long long added = 0;
  for (size_t point = 0; point < states.size(); ++point) {
    if (!states[point].concluded() || recorded.count(static_cast<long long>(point)) != 0) continue;
    record_search(static_cast<long long>(point), states[point]);
    ++added;
  }
  return added;
}

}  // namespace cartpole
