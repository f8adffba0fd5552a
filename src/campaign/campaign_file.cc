#include "cartpole/campaign/campaign_file.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <limits>
#include <memory>

#include "src/config/yaml_reader.h"
#include "cartpole/core/name_lists.h"
#include "cartpole/core/error.h"
#include "src/core/number_format.h"
#include "cartpole/core/tape.h"
#include "src/core/shell_words.h"
#include "src/io/file_digest.h"
#include "cartpole/metrics/metric_registry.h"
#include "src/scenario/scenario.h"
#include "src/campaign/campaign_inputs.h"
#include "src/campaign/distribution_registry.h"
#include "src/campaign/search_axis.h"

namespace cartpole {
namespace fs = std::filesystem;
namespace {

// A campaign of more runs than this is a typo, not a plan (1e8 runs of 10 s is years of CPU).
constexpr long long kMaxRuns = 100'000'000;
// Each axis is checked by loading the base scenario with it; a campaign varies a handful of keys.
constexpr size_t kMaxAxes = 1000;
// A null (`~`, `null`, or a key with nothing after its colon) anywhere in a campaign is refused at
// its line: a scenario reads a null as "not given", so an axis, choice or compare value of null
// would silently run the key's default, and elsewhere it hides a value the user meant to write.
[[noreturn]] void fail_null(const std::string& file, int line, const std::string& path) {
  throw Error(file + ":" + std::to_string(line) + ": " + path +
              ": expected a value, got nothing (null): a null given to a scenario key silently becomes the key's "
              "default; write the value, or leave an optional key out");
}

void refuse_nulls(const YAML::Node& node, const std::string& file, const std::string& path, int line) {
  if (!node.Mark().is_null()) line = node.Mark().line + 1;
  if (node.IsNull()) fail_null(file, line, path);
  if (node.IsSequence()) {
    for (size_t i = 0; i < node.size(); ++i) refuse_nulls(node[i], file, path + "[" + std::to_string(i) + "]", line);
  } else if (node.IsMap()) {
    for (const auto& entry : node) {
      const std::string key = entry.first.IsScalar() ? entry.first.Scalar() : std::string("(a non-scalar key)");
      const std::string full = path.empty() ? key : path + "." + key;
      const int key_line = entry.first.Mark().is_null() ? line : entry.first.Mark().line + 1;
      // At the key's line: the mark of a value left empty points past it.
      if (entry.second.IsNull()) fail_null(file, key_line, full);
      refuse_nulls(entry.second, file, full, key_line);
    }
  }
}

// A grid axis of `count` values after axes making `grid_before` points: refused before its values
// are made, so that twenty axes of a million values each cannot exhaust memory first.
void require_grid_fits(YamlReader& spec, const std::string& key, long long count, long long grid_before) {
  if (count > kMaxRuns / grid_before) {
    spec.fail(key, std::to_string(count) + " values after axes making " + std::to_string(grid_before) +
                       " grid points make more than " + std::to_string(kMaxRuns) + " runs");
  }
}

std::vector<std::string> spaced_values(YamlReader& spec, const std::string& key, bool logarithmic,
                                       long long grid_before) {
  YamlReader range = spec.mapping(key);
  const double start = range.number("start", std::nullopt, logarithmic ? Domain::positive : Domain::any);
  const double stop = range.number("stop", std::nullopt, logarithmic ? Domain::positive : Domain::any);
  const long long count = range.integer("count", std::nullopt, 1, kMaxAxisValues);
  range.finish();
  require_grid_fits(spec, key, count, grid_before);
  if (!std::isfinite(start) || !std::isfinite(stop)) spec.fail(key, "start and stop must be finite");
  // The values between are start + f·(stop − start): a span beyond the double range would make them inf.
  if (!std::isfinite(stop - start)) {
    spec.fail(key, "stop - start (" + format_double(stop) + " - " + format_double(start) +
                       ") is beyond the range of a double: the values between would be infinite");
  }
  if (count == 1 && start != stop) spec.fail(key, "count 1 needs start == stop (got " +
                                                      format_double(start) + " and " + format_double(stop) + ")");
  std::vector<std::string> values;
  for (long long i = 0; i < count; ++i) {
    const double f = count == 1 ? 0.0 : static_cast<double>(i) / static_cast<double>(count - 1);
    // The ends are exact: start and stop as written.
    double v = i == 0 ? start : i == count - 1 ? stop
               : logarithmic ? std::exp(std::log(start) + f * (std::log(stop) - std::log(start)))
                             : start + f * (stop - start);
    values.push_back(format_double(v));
  }
  return values;
}

// SQLite's column names ignore ASCII case, and each axis is a column of the results database.
bool same_ignoring_case(const std::string& a, const std::string& b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::tolower(static_cast<unsigned char>(x)) == std::tolower(static_cast<unsigned char>(y));
         });
}

// The newest axis against those before it.
void require_distinct_keys(const std::vector<CampaignAxis>& axes) {
  const CampaignAxis& last = axes.back();
  for (size_t i = 0; i + 1 < axes.size(); ++i) {
    const CampaignAxis& other = axes[i];
    if (keys_overlap(other.key, last.key)) {
      throw Error(last.location, "axis '" + last.key + "' " +
                  (other.key == last.key ? std::string("is varied twice") : "overlaps axis '" + other.key + "'") +
                  " (first at " + other.where + "); one of the two would silently override the other");
    }
    if (same_ignoring_case(other.key, last.key)) {
      throw Error(last.location, "axis '" + last.key + "' differs from axis '" + other.key + "' (" + other.where +
                  ") only in letter case, which the results database's columns do not tell apart");
    }
  }
}

// `grid_before`: the grid points the axes before this one make.
CampaignAxis read_axis(YamlReader& spec, long long grid_before) {
  CampaignAxis axis;
  axis.where = spec.where("key");
  axis.location = spec.location("key");
  axis.key = spec.text("key", std::nullopt);
  if (axis.key.empty()) spec.fail("key", "expected a scenario key path, got an empty one");
  // The keys that name an axis's kind: the grid kinds, the registered distributions, search.
  std::vector<std::string> kinds = axis_grid_kinds();
  const std::vector<std::string> distributions = distribution_registry().names();
  kinds.insert(kinds.end(), distributions.begin(), distributions.end());
  kinds.push_back(kSearchAxisKind);
  std::vector<std::string> known = {"key"};
  known.insert(known.end(), kinds.begin(), kinds.end());
  spec.require_known_keys(known);
  std::vector<std::string> given;
  for (const std::string& kind : kinds) {
    if (spec.has(kind)) given.push_back(kind);
  }
  if (given.size() != 1) {
    spec.fail("key", "axis '" + axis.key + "' needs exactly one of " + join(kinds) + " (found " +
                         (given.empty() ? std::string("none") : std::to_string(given.size())) + ")");
  }
  const std::string& kind = given.front();
  if (kind == "values") {
    const YAML::Node list = value_list(spec, kind);
    require_grid_fits(spec, kind, static_cast<long long>(list.size()), grid_before);
    for (const YAML::Node& value : list) axis.values.push_back(yaml_flow_text(value));
    spec.set_resolved(kind, list);
  } else if (kind == "linspace" || kind == "logspace") {
    axis.values = spaced_values(spec, kind, kind == "logspace", grid_before);
  } else if (kind == kSearchAxisKind) {
    read_search_axis(spec, axis);
  } else {
    axis.kind = AxisKind::random;
    axis.distribution_name = kind;
    axis.distribution = distribution_registry().get(kind, axis.where).read(spec, kind);
  }
  spec.finish();
  return axis;
}

// The run statuses a campaign records a run with, that a pass may name ("invalid", a scenario the
// draw made unloadable, never passes).
std::vector<std::string> recorded_statuses() {
  std::vector<std::string> statuses;
  for (const std::string& status : run_status_names()) {
    if (status != to_string(RunStatus::interrupted)) statuses.push_back(status);
  }
  return statuses;
}

void read_pass(YamlReader& r, Campaign& c) {
  YamlReader pass = r.mapping("pass");
  pass.require_known_keys({"status", "metrics"});
  if (pass.has("status")) {
    const YAML::Node statuses = pass.raw("status");
    const std::vector<std::string>& known = run_status_names();
    std::vector<std::string> list;
    auto add = [&](const YAML::Node& node) {
      if (!node.IsScalar()) pass.fail("status", "expected a run status, got " + describe_yaml(node));
      if (std::find(known.begin(), known.end(), node.Scalar()) == known.end()) {
        pass.fail("status", "unknown run status '" + node.Scalar() + "'" + did_you_mean(node.Scalar(), known) +
                                "; statuses: " + join(known));
      }
      // A campaign records no interrupted run (an interrupted run is not finished: a rerun does it
      // again), so a pass on that status alone could never be met, and beside others it means nothing.
      if (node.Scalar() == to_string(RunStatus::interrupted)) {
        pass.fail("status", "'interrupted' is a status no campaign run is recorded with (an interrupted run is "
                            "run again on resume), so it can never pass; statuses a run is recorded with: " +
                                join(recorded_statuses()));
      }
      list.push_back(node.Scalar());
    };
    if (statuses.IsSequence()) {
      for (const YAML::Node& s : statuses) add(s);
    } else {
      add(statuses);
    }
    if (list.empty()) pass.fail("status", "expected at least one status");
    c.pass_statuses = list;
    pass.set_resolved("status", statuses);
  } else {
    YAML::Node defaults(YAML::NodeType::Sequence);
    defaults.push_back("completed");
    pass.set_resolved("status", defaults);
  }
  YamlReader metrics = pass.mapping("metrics");
  for (auto& [name, node] : metrics.take_remaining()) {
    const MetricDefinition& metric = metric_registry().get(name, metrics.location(name));
    YamlReader bound = metrics.mapping(name);
    MetricBound b;
    b.metric = name;
    b.where = metrics.where(name);
    if (bound.has("min")) b.min = bound.number("min", std::nullopt);
    if (bound.has("max")) b.max = bound.number("max", std::nullopt);
    // Bounds no finite value can meet.
    if (b.min && *b.min == std::numeric_limits<double>::infinity()) {
      bound.fail("min", "a min of .inf can never be met (metric values are finite)");
    }
    if (b.max && *b.max == -std::numeric_limits<double>::infinity()) {
      bound.fail("max", "a max of -.inf can never be met (metric values are finite)");
    }
    if (b.max && metric.least && *b.max < *metric.least) {
      bound.fail("max", "metric '" + name + "' is never below " + format_double(*metric.least) + " [" +
                            metric.unit + "] (" + metric.definition + "), so a max of " + format_double(*b.max) +
                            " can never be met");
    }
    bound.finish();
    if (!b.min && !b.max) metrics.fail(name, "expected min and/or max");
    if (b.min && b.max && !(*b.min <= *b.max)) {
      metrics.fail(name, "min must not exceed max (got min " + format_double(*b.min) + ", max " +
                             format_double(*b.max) + "): no value can meet both");
    }
    c.pass.push_back(b);
  }
  pass.finish();
}

}  // namespace

long long Campaign::grid_points() const {
  long long points = 1;
  for (const CampaignAxis& axis : axes) {
    if (axis.grid()) points *= static_cast<long long>(axis.values.size());
  }
  return points;
}

const CampaignAxis* Campaign::search_axis() const {
  for (const CampaignAxis& axis : axes) {
    if (axis.kind == AxisKind::search) return &axis;
  }
  return nullptr;
}

long long Campaign::runs_per_point() const {
  const CampaignAxis* search = search_axis();
  return search != nullptr ? search_probe_slots(*search) : std::max<long long>(samples, 1);
}

long long Campaign::runs() const { return grid_points() * runs_per_point(); }

std::string axis_kind_name(const CampaignAxis& axis) {
  switch (axis.kind) {
    case AxisKind::values: return "grid";
    case AxisKind::random: return axis.distribution_name;
    case AxisKind::search: return kSearchAxisKind;
  }
  return "";
}

namespace {

// `against_base`: also check the base scenario (it exists, takes every varied key) and digest it;
// without, only the campaign's own text is read (a results database's copy of it: the plan and
// the criteria need nothing else).
Campaign read_campaign(const YAML::Node& root, const std::string& path, bool against_base,
                       const std::vector<std::string>& base_overrides) {
  refuse_nulls(root, path, "", 1);
  auto source = std::make_shared<YamlSource>();
  source->file = path;
  YAML::Node resolved(YAML::NodeType::Map);
  YamlReader r(root, "", source, resolved);
  // `set` is how the resolved text records the command line's --set; a campaign file states its
  // overrides as the base scenario's own fields, or on the command line.
  std::vector<std::string> known = {"name", "description", "base", "seed", "vary", "samples", "pass", "compare"};
  if (!against_base) known.push_back("set");
  r.require_known_keys(known);

  Campaign c;
  c.file = path;
  c.name = r.text("name", fs::path(path).stem().string());
  if (const std::string problem = control_character_problem(c.name); !problem.empty()) {
    r.fail("name", "expected a name on one line, without control characters; it " + problem);
  }
  c.description = r.text("description", "");
  const std::string base = r.text("base", std::nullopt);
  const fs::path base_path = fs::path(base).is_absolute() ? fs::path(base) : fs::path(path).parent_path() / base;
  std::error_code error;
  if (against_base && !fs::is_regular_file(base_path, error)) {
    r.fail("base", "no scenario file at '" + base_path.string() + "'");
  }
  c.base = fs::absolute(base_path).lexically_normal().string();
  resolved["base"] = c.base;
  c.base_overrides = base_overrides;
  if (!against_base && r.has("set")) {
    const YAML::Node set = r.raw("set");
    if (!set.IsSequence()) r.fail("set", "expected a list of key.path=value overrides, got " + describe_yaml(set));
    for (const YAML::Node& entry : set) {
      if (!entry.IsScalar()) r.fail("set", "expected key.path=value text, got " + describe_yaml(entry));
      c.base_overrides.push_back(entry.Scalar());
    }
  }
  if (!c.base_overrides.empty()) {
    // Only when given, so that the resolved text (and digest) of a campaign without --set stays
    // what it was before the option existed.
    YAML::Node set(YAML::NodeType::Sequence);
    for (const std::string& assignment : c.base_overrides) set.push_back(assignment);
    resolved["set"] = set;
  }
  c.seed = static_cast<std::uint64_t>(r.integer("seed", std::nullopt, 0));
  long long grid = 1;
  std::vector<YamlReader> specs = r.sequence_of_mappings("vary");
  if (specs.size() > kMaxAxes) {
    r.fail("vary", std::to_string(specs.size()) + " axes; a campaign varies at most " + std::to_string(kMaxAxes) +
                       " keys");
  }
  for (YamlReader& spec : specs) {
    c.axes.push_back(read_axis(spec, grid));
    if (c.axes.back().grid()) grid *= static_cast<long long>(c.axes.back().values.size());
    require_distinct_keys(c.axes);
  }
  c.samples = r.integer("samples", 0, 0, kMaxRuns);
  require_one_search_alone(c, r);
  for (const CampaignAxis& axis : c.axes) {
    if (axis.random() && c.samples == 0) {
      throw Error(axis.location, "axis '" + axis.key + "' draws random values: the campaign needs samples: N "
                  "(draws per grid point)");
    }
  }
  read_pass(r, c);
  if (r.has("compare")) {
    const YAML::Node compare = r.raw("compare");
    if (!compare.IsMap() || compare.size() == 0) {
      r.fail("compare", "expected a mapping of scenario keys for the second configuration, got " + describe_yaml(compare));
    }
    // A compare key may not overlap a varied one (check_against_base()).
    for (const auto& entry : compare) c.compare.emplace_back(entry.first.Scalar(), yaml_flow_text(entry.second));
    resolved["compare"] = compare;
    if (const CampaignAxis* search = c.search_axis()) {
      r.fail("compare", "a campaign with a search axis ('" + search->key + "', " + search->where + ") cannot compare: "
                        "each configuration's probes follow its own outcomes, so the two would not run the same "
                        "values; search each configuration in a campaign of its own");
    }
  }
  r.finish();
  double run_count = 1.0;
  for (const CampaignAxis& axis : c.axes) {
    if (axis.grid()) run_count *= static_cast<double>(axis.values.size());
  }
  run_count *= static_cast<double>(c.runs_per_point());
  if (run_count > static_cast<double>(kMaxRuns)) {
    throw Error(path + ": the campaign has " + format_double(run_count) + " runs per configuration (more than " +
                std::to_string(kMaxRuns) + ")");
  }
  if (!against_base) {
    YAML::Emitter text;
    text << resolved;
    c.resolved_text = text.c_str();
    return c;
  }
  YAML::Emitter text;
  text << resolved;
  c.resolved_text = text.c_str();
  c.input_files = check_against_base(c, r.where("base"), r.where("compare"));
  // A resumed campaign must be the same campaign on the same files: the scenarios, models and
  // plugins are named, not copied, so their bytes are part of what identifies the campaign.
  c.inputs_digest = sha256_hex(c.input_files_json());
  c.digest = campaign_digest(c.resolved_text, c.inputs_digest);
  return c;
}

}  // namespace

Campaign load_campaign(const std::string& path, const std::vector<std::string>& base_overrides) {
  // The path and the name reach batch scripts, a printed scenario's comment and messages: one line.
  if (const std::string problem = control_character_problem(path); !problem.empty()) {
    throw Error("the campaign file's path " + problem + ": rename the file");
  }
  return read_campaign(load_yaml_mapping_file(path, "campaign"), path, true, base_overrides);
}

std::string base_overrides_difference(const std::string& recorded_file, const std::string& recorded_text,
                                      const Campaign& campaign, const std::string& where) {
  if (recorded_file != fs::absolute(campaign.file).lexically_normal().string()) return "";
  const Campaign recorded = read_resolved_campaign(recorded_text, where);
  if (recorded.base_overrides == campaign.base_overrides) return "";
  const auto listed = [](const std::vector<std::string>& set) {
    std::string text;
    for (const std::string& assignment : set) text += (text.empty() ? "--set " : " --set ") + shell_quoted(assignment);
    return text.empty() ? std::string("no --set") : text;
  };
  return " with " + listed(recorded.base_overrides) + " (now " + listed(campaign.base_overrides) + ")";
}

CompiledScenario Campaign::compile_run(const std::vector<std::string>& run_overrides) const {
  if (base_scenario != nullptr) return base_scenario->with_overrides(run_overrides);
  std::vector<std::string> all = base_overrides;
  all.insert(all.end(), run_overrides.begin(), run_overrides.end());
  return compile_scenario(base, all);
}

std::string campaign_digest(const std::string& resolved_text, const std::string& inputs_digest) {
  return sha256_hex(resolved_text + "\nbase " + inputs_digest);
}

Campaign read_resolved_campaign(const std::string& resolved_text, const std::string& where) {
  YAML::Node root;
  try {
    root = YAML::Load(resolved_text);
  } catch (const YAML::Exception& e) {
    throw Error(where + ": malformed YAML: " + e.msg);
  }
  if (!root.IsMap()) throw Error(where + ": expected a mapping, got " + describe_yaml(root));
  return read_campaign(root, where, false, {});
}

}  // namespace cartpole
