#include "src/campaign/search_axis.h"

#include <cmath>

#include "cartpole/core/error.h"
#include "src/core/number_format.h"
#include "src/core/pass_fail_scan.h"

namespace cartpole {
namespace {

double finite(YamlReader& r, const std::string& key, Domain domain) {
  const double v = r.number(key, std::nullopt, domain);
  if (!std::isfinite(v)) r.fail(key, "expected a finite number, got '" + std::string(v > 0 ? ".inf" : "-.inf") + "'");
  return v;
}

double prescan_value(const CampaignAxis& axis, int i) {
  if (i == 0) return axis.lower;
  if (i == kSearchPrescanPoints - 1) return axis.upper;  // the ends exact, as written
  return axis.lower + (axis.upper - axis.lower) * i / (kSearchPrescanPoints - 1);
}

std::string scan_text(const std::vector<SearchProbe>& probes) {
  std::string text;
  for (const SearchProbe& p : probes) {
    if (!text.empty()) text += "; ";
    text += p.value + ": " + (p.passed ? "pass" : "fail") + " (" + p.result + ")";
  }
  return text;
}

}  // namespace

// `search: {lower, upper, tolerance}`: a bracket of finite numbers and a tolerance inside it.
void read_search_axis(YamlReader& spec, CampaignAxis& axis) {
  YamlReader d = spec.mapping("search");
  axis.kind = AxisKind::search;
  axis.lower = finite(d, "lower", Domain::any);
  axis.upper = finite(d, "upper", Domain::any);
  axis.tolerance = finite(d, "tolerance", Domain::any);
  if (!(axis.lower < axis.upper)) {
    d.fail("upper", "expected lower < upper, got lower " + format_double(axis.lower) + ", upper " + format_double(axis.upper));
  }
  if (!std::isfinite(axis.upper - axis.lower)) d.fail("upper", "upper - lower is beyond the range of a double");
  if (!(axis.tolerance > 0.0) || !(axis.tolerance < axis.upper - axis.lower)) {
    d.fail("tolerance", "expected a tolerance > 0 and below the bracket's width " + format_double(axis.upper - axis.lower) +
                            " (the final bracket's width, in the key's unit), got " + format_double(axis.tolerance));
  }
  if (search_bisections(axis) > kMaxSearchBisections) {
    d.fail("tolerance", "a tolerance of " + format_double(axis.tolerance) + " takes more than " + std::to_string(kMaxSearchBisections) +
                            " halvings of the bracket, finer than a double resolves it");
  }
  d.finish();
}

// At most one search axis, and none beside random draws: a point's probes share one seed and
// differ in the searched value alone (random draws per run would change the scenario per probe).
void require_one_search_alone(const Campaign& c, YamlReader& r) {
  const CampaignAxis* first = nullptr;
  for (const CampaignAxis& axis : c.axes) {
    if (axis.kind != AxisKind::search) continue;
    if (first != nullptr) {
      throw Error(axis.location, "axis '" + axis.key + "' is a second search axis (the first is '" + first->key +
                  "', " + first->where + "); a campaign searches one key, in every point of its other axes");
    }
    first = &axis;
  }
  if (first == nullptr) return;
  for (const CampaignAxis& axis : c.axes) {
    if (axis.random()) {
      throw Error(axis.location, "axis '" + axis.key + "' draws random values, beside the search axis '" + first->key +
                  "' (" + first->where + "): a search's probes must differ in the searched value alone; make it a "
                  "grid axis (values, linspace)");
    }
  }
  if (c.samples != 0) {
    r.fail("samples", "a campaign with a search axis ('" + first->key + "') runs its probes per grid point, not "
                      "samples; leave samples out");
  }
}

int search_bisections(const CampaignAxis& axis) {
  const double scan_step = (axis.upper - axis.lower) / (kSearchPrescanPoints - 1);
  if (!(scan_step > axis.tolerance)) return 0;
  return static_cast<int>(std::ceil(std::log2(scan_step / axis.tolerance)));
}

int search_probe_slots(const CampaignAxis& axis) { return kSearchPrescanPoints + search_bisections(axis); }

std::string to_string(SearchOutcome outcome) {
  switch (outcome) {
    case SearchOutcome::searching: return "searching";
    case SearchOutcome::found: return "found";
    case SearchOutcome::both_pass: return "both ends pass";
    case SearchOutcome::both_fail: return "both ends fail";
    case SearchOutcome::not_monotone: return "not monotone";
  }
  return "";
}

PointSearch search_point(const CampaignAxis& axis, const std::vector<SearchProbe>& probes) {
  PointSearch state;
  const size_t prescan = kSearchPrescanPoints;
  if (probes.size() < prescan) {
    state.runs_used = static_cast<long long>(probes.size());
    state.next_value = format_double(prescan_value(axis, static_cast<int>(probes.size())));
    return state;
  }
  state.runs_used = static_cast<long long>(prescan);
  const std::vector<SearchProbe> scan(probes.begin(), probes.begin() + static_cast<long>(prescan));
  std::vector<bool> passed;
  for (const SearchProbe& p : scan) passed.push_back(p.passed);
  const ScanClassification classified = classify_scan(passed);
  const bool low = scan.front().passed;
  if (classified.verdict == ScanVerdict::both_pass || classified.verdict == ScanVerdict::both_fail) {
    state.outcome = low ? SearchOutcome::both_pass : SearchOutcome::both_fail;
    state.message = to_string(state.outcome) + " (" + scan.front().value + ": " + scan.front().result + "; " +
                    scan.back().value + ": " + scan.back().result + "): the bracket does not bracket a boundary";
    return state;
  }
  if (classified.verdict == ScanVerdict::not_monotone) {
    state.outcome = SearchOutcome::not_monotone;
    state.message = "not monotone: pass and fail alternate along the pre-scan (" + scan_text(scan) + ")";
    return state;
  }
  const size_t at = classified.change_at;
  state.low_passes = low;
  // The values as the rows record them (format_double round-trips), so a resume derives the same.
  double a = prescan_value(axis, static_cast<int>(at)), b = prescan_value(axis, static_cast<int>(at) + 1);
  bool a_passes = scan[at].passed;
  const size_t slots = static_cast<size_t>(search_probe_slots(axis));
  for (size_t k = prescan;; ++k) {
    const double middle = 0.5 * (a + b);
    // Narrow enough, out of slots, or a double apart (nothing left between them).
    if (b - a <= axis.tolerance || k >= slots || !(middle > a && middle < b)) break;
    const std::string text = format_double(middle);
    if (k >= probes.size()) {
      state.runs_used = static_cast<long long>(k);
      state.next_value = text;
      return state;
    }
    if (probes[k].passed == a_passes) {
      a = middle;
    } else {
      b = middle;
    }
    state.runs_used = static_cast<long long>(k + 1);
  }
  state.outcome = SearchOutcome::found;
  state.lower = a;
  state.upper = b;
  return state;
}

SearchSequence::SearchSequence(const CampaignAxis& axis)
    : axis_(axis), slots_(axis.kind == AxisKind::search ? search_probe_slots(axis) : 1) {}

std::string SearchSequence::expect(long long index, std::string& value) const {
  const long long point = index / slots_, slot = index % slots_;
  const std::vector<SearchProbe> none;
  const std::vector<SearchProbe>& probes = point == point_ ? probes_ : none;
  if (slot != static_cast<long long>(probes.size())) {
    return "probe " + std::to_string(slot) + " of grid point " + std::to_string(point) + ", but the point has " +
           std::to_string(probes.size()) + " probe rows before it (a point's probes run in order)";
  }
  const PointSearch state = search_point(axis_, probes);
  if (state.concluded()) {
    return "a probe after grid point " + std::to_string(point) + "'s search concluded (" + to_string(state.outcome) +
           " after " + std::to_string(state.runs_used) + " runs)";
  }
  value = state.next_value;
  return "";
}

void SearchSequence::add(long long index, const SearchProbe& probe) {
  const long long point = index / slots_;
  if (point != point_) {
    point_ = point;
    probes_.clear();
  }
  probes_.push_back(probe);
}

}  // namespace cartpole
