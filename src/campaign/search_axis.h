// A campaign's search axis (`{key: K, search: {lower: L, upper: U, tolerance: T}}`): in every grid
// point, the pass/fail boundary of K by a pre-scan and bisection, as a fixed-size plan so that
// resume, shards, merge and Slurm work as for a grid. Each point has search_probe_slots() run
// indices (point × slots + probe); probe k's value is a pure function of probes 0..k-1's outcomes
// (search_point), so a database's rows can be re-derived and checked, and a resume runs only what
// is missing. The pre-scan is kSearchPrescanPoints values, ends included, evenly spaced: both ends
// passing or both failing, or more than one pass/fail change along it, ends the point's search
// with that reason (never bisected). Otherwise the interval with the change is halved until it is
// no wider than T: ceil(log2(((U − L) / (P − 1)) / T)) probes. Slots a point does not need (a
// refused pre-scan, a bracket that stopped halving) are never run and are not missing.
#pragma once

#include <string>
#include <vector>

#include "cartpole/campaign/campaign_file.h"
#include "src/config/yaml_reader.h"
#include "src/scenario/scenario.h"

namespace cartpole {

constexpr int kSearchPrescanPoints = 5;
// More halvings than this cannot narrow a double bracket further (2^-64 of it is below its ULP).
constexpr int kMaxSearchBisections = 64;

// Reads the `search` mapping of an axis (lower < upper finite, 0 < tolerance < upper − lower).
void read_search_axis(YamlReader& spec, CampaignAxis& axis);
// At most one search axis, no random axis or samples beside it (file:line errors).
void require_one_search_alone(const Campaign& campaign, YamlReader& campaign_reader);

int search_bisections(const CampaignAxis& axis);   // the bisection probes after the pre-scan
int search_probe_slots(const CampaignAxis& axis);  // kSearchPrescanPoints + search_bisections

// One finished probe of a point, in probe order.
struct SearchProbe {
  std::string value;   // the key's value, as the row records it
  bool passed = false;
  std::string result;  // the run's status, for messages
};

enum class SearchOutcome { searching, found, both_pass, both_fail, not_monotone };
std::string to_string(SearchOutcome outcome);  // "searching", "found", "both ends pass", ...

struct PointSearch {
  SearchOutcome outcome = SearchOutcome::searching;
  std::string next_value;   // searching: the value of the next probe
  long long runs_used = 0;  // the probes so far (concluded: the probes the search took)
  bool low_passes = true;   // found: the lower end passes, the upper fails (else the reverse)
  double lower = 0.0, upper = 0.0;  // found: the final bracket
  double boundary() const { return 0.5 * (lower + upper); }
  std::string message;      // a refusal: what the ends or the pre-scan gave
  bool concluded() const { return outcome != SearchOutcome::searching; }
};

// The state of one point's search after `probes` (the first probes.size() slots). Probes after a
// conclusion are ignored by it: the caller refuses them.
PointSearch search_point(const CampaignAxis& axis, const std::vector<SearchProbe>& probes);

// Checks a database's probe rows in run-index order: each the next probe of its point, with the
// value that point's earlier probes give.
class SearchSequence {
 public:
  explicit SearchSequence(const CampaignAxis& axis);
  // "" and `value` set to what probe `index` must have; else what is wrong with it.
  std::string expect(long long index, std::string& value) const;
  void add(long long index, const SearchProbe& probe);

 private:
  CampaignAxis axis_;
  long long slots_ = 1;
  long long point_ = -1;
  std::vector<SearchProbe> probes_;  // of point_, in order
};

}  // namespace cartpole
