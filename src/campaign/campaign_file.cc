#include "cartpole/campaign/campaign_file.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <limits>
#include <memory>

#include "cartpole/config/yaml_reader.h"
#include "cartpole/core/did_you_mean.h"
#include "cartpole/core/error.h"
#include "cartpole/core/number_format.h"
#include "cartpole/core/run_result.h"
#include "cartpole/core/shell_words.h"
#include "cartpole/core/text.h"
#include "cartpole/io/file_digest.h"
#include "cartpole/metrics/metric_registry.h"
#include "cartpole/scenario/scenario.h"

namespace cartpole {
namespace fs = std::filesystem;
namespace {

// A campaign of more runs than this is a typo, not a plan (1e8 runs of 10 s is years of CPU).
constexpr long long kMaxRuns = 100'000'000;
constexpr long long kMaxAxisValues = 1'000'000;
// Each axis is checked by loading the base scenario with it; a campaign varies a handful of keys.
constexpr size_t kMaxAxes = 1000;

std::string yaml_text(const YAML::Node& node) {
  YAML::Emitter out;
  out << YAML::Flow << node;
  return out.c_str();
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

// One key path inside the other ("initial_state" and "initial_state.theta", "disturbances" and
// "disturbances[0].magnitude"), or the same: the two would override each other, one silently.
bool keys_overlap(const std::string& a, const std::string& b) {
  const std::string& shorter = a.size() <= b.size() ? a : b;
  const std::string& longer = a.size() <= b.size() ? b : a;
  if (longer.compare(0, shorter.size(), shorter) != 0) return false;
  return longer.size() == shorter.size() || longer[shorter.size()] == '.' || longer[shorter.size()] == '[';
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
      throw Error(last.where + ": axis '" + last.key + "' " +
                  (other.key == last.key ? std::string("is varied twice") : "overlaps axis '" + other.key + "'") +
                  " (first at " + other.where + "); one of the two would silently override the other");
    }
    if (same_ignoring_case(other.key, last.key)) {
      throw Error(last.where + ": axis '" + last.key + "' differs from axis '" + other.key + "' (" + other.where +
                  ") only in letter case, which the results database's columns do not tell apart");
    }
  }
}

// `grid_before`: the grid points the axes before this one make.
CampaignAxis read_axis(YamlReader& spec, long long grid_before) {
  CampaignAxis axis;
  axis.where = spec.where("key");
  axis.key = spec.text("key", std::nullopt);
  if (axis.key.empty()) spec.fail("key", "expected a scenario key path, got an empty one");
  const std::vector<std::string> kinds = {"values", "linspace", "logspace", "uniform", "normal", "lognormal", "choice"};
  spec.require_known_keys({"key", "values", "linspace", "logspace", "uniform", "normal", "lognormal", "choice"});
  std::vector<std::string> given;
  for (const std::string& kind : kinds) {
    if (spec.has(kind)) given.push_back(kind);
  }
  if (given.size() != 1) {
    spec.fail("key", "axis '" + axis.key + "' needs exactly one of values, linspace, logspace, uniform, normal, "
                     "lognormal, choice (found " + (given.empty() ? std::string("none") : std::to_string(given.size())) + ")");
  }
  const std::string& kind = given.front();
  if (kind == "values" || kind == "choice") {
    const YAML::Node list = spec.raw(kind);
    if (!list.IsSequence() || list.size() == 0) {
      spec.fail(kind, "expected a non-empty list of values, got " +
                          (list.IsSequence() ? std::string("an empty list") : describe_yaml(list)));
    }
    if (list.size() > static_cast<size_t>(kMaxAxisValues)) spec.fail(kind, "more than 1000000 values");
    if (kind == "values") require_grid_fits(spec, kind, static_cast<long long>(list.size()), grid_before);
    for (const YAML::Node& value : list) axis.values.push_back(yaml_text(value));
    axis.kind = kind == "values" ? AxisKind::values : AxisKind::choice;
    spec.set_resolved(kind, list);
  } else if (kind == "linspace" || kind == "logspace") {
    axis.values = spaced_values(spec, kind, kind == "logspace", grid_before);
    axis.kind = AxisKind::values;
  } else {
    YamlReader d = spec.mapping(kind);
    if (kind == "uniform") {
      axis.kind = AxisKind::uniform;
      axis.a = d.number("low", std::nullopt);
      axis.b = d.number("high", std::nullopt);
      if (!(axis.a < axis.b) || !std::isfinite(axis.a) || !std::isfinite(axis.b)) {
        spec.fail(kind, "expected finite low < high, got low " + format_double(axis.a) + ", high " + format_double(axis.b));
      }
    } else if (kind == "normal") {
      axis.kind = AxisKind::normal;
      axis.a = d.number("mean", std::nullopt);
      axis.b = d.number("std", std::nullopt, Domain::positive);
    } else {
      axis.kind = AxisKind::lognormal;
      axis.a = d.number("mu", std::nullopt);
      axis.b = d.number("sigma", std::nullopt, Domain::positive);
    }
    d.finish();
  }
  spec.finish();
  return axis;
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
    metric_registry().get(name, metrics.where(name) + ": pass.metrics");
    YamlReader bound = metrics.mapping(name);
    MetricBound b;
    b.metric = name;
    b.where = metrics.where(name);
    if (bound.has("min")) b.min = bound.number("min", std::nullopt);
    if (bound.has("max")) b.max = bound.number("max", std::nullopt);
    bound.finish();
    if (!b.min && !b.max) metrics.fail(name, "expected min and/or max");
    if (b.min && b.max && !(*b.min <= *b.max)) metrics.fail(name, "min must not exceed max");
    c.pass.push_back(b);
  }
  pass.finish();
}

// The base scenario file's bytes and those of the model file it names, in one SHA-256.
std::string base_inputs_digest(const std::string& base, const std::string& where) {
  Scenario scenario;
  try {
    scenario = load_scenario(base);
  } catch (const Error& e) {
    throw Error(where + ": the base scenario alone: " + e.what());
  }
  return sha256_hex(sha256_hex_of_file(base) + " " + base + "\n" + sha256_hex_of_file(scenario.model_path) + " " +
                    scenario.model_path + "\n");
}

}  // namespace

long long Campaign::grid_points() const {
  long long points = 1;
  for (const CampaignAxis& axis : axes) {
    if (axis.grid()) points *= static_cast<long long>(axis.values.size());
  }
  return points;
}

long long Campaign::runs() const { return grid_points() * std::max<long long>(samples, 1); }

namespace {

// `against_base`: also check the base scenario (it exists, takes every varied key) and digest it;
// without, only the campaign's own text is read (a results database's copy of it: the plan and
// the criteria need nothing else).
Campaign read_campaign(const YAML::Node& root, const std::string& path, bool against_base) {
  auto source = std::make_shared<YamlSource>();
  source->file = path;
  YAML::Node resolved(YAML::NodeType::Map);
  YamlReader r(root, "", source, resolved);
  r.require_known_keys({"name", "description", "base", "seed", "vary", "samples", "pass", "compare"});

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
  for (const CampaignAxis& axis : c.axes) {
    if (!axis.grid() && c.samples == 0) {
      throw Error(axis.where + ": axis '" + axis.key + "' draws random values: the campaign needs samples: N "
                  "(draws per grid point)");
    }
  }
  read_pass(r, c);
  if (r.has("compare")) {
    const YAML::Node compare = r.raw("compare");
    if (!compare.IsMap() || compare.size() == 0) {
      r.fail("compare", "expected a mapping of scenario keys for the second configuration, got " + describe_yaml(compare));
    }
    // Applied after the axis values: a compare key covering a varied one (controller over
    // controller.q_theta) replaces it in the second configuration, by design.
    for (const auto& entry : compare) c.compare.emplace_back(entry.first.Scalar(), yaml_text(entry.second));
    resolved["compare"] = compare;
  }
  r.finish();
  // Every key must be one the base scenario takes: load it with each axis's first value (and the
  // compare overrides), so a misspelled key fails here, at its line, not in run 4711.
  double run_count = 1.0;
  for (const CampaignAxis& axis : c.axes) {
    if (axis.grid()) run_count *= static_cast<double>(axis.values.size());
  }
  run_count *= static_cast<double>(std::max<long long>(c.samples, 1));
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
  for (const CampaignAxis& axis : c.axes) {
    // A value the axis can take: its first listed value, else the distribution's centre.
    std::string value;
    switch (axis.kind) {
      case AxisKind::values:
      case AxisKind::choice: value = axis.values.front(); break;
      case AxisKind::uniform: value = format_double(0.5 * (axis.a + axis.b)); break;
      case AxisKind::normal: value = format_double(axis.a); break;
      case AxisKind::lognormal: value = format_double(std::exp(axis.a)); break;
    }
    try {
      load_scenario(c.base, {axis.key + "=" + value});
    } catch (const Error& e) {
      throw Error(axis.where + ": vary '" + axis.key + "' = " + value + " on the base scenario: " + e.what());
    }
  }
  if (c.has_compare()) {
    std::vector<std::string> overrides;
    for (const auto& [key, value] : c.compare) overrides.push_back(key + "=" + value);
    try {
      load_scenario(c.base, overrides);
    } catch (const Error& e) {
      throw Error(r.where("compare") + ": compare on the base scenario: " + e.what());
    }
  }
  YAML::Emitter text;
  text << resolved;
  c.resolved_text = text.c_str();
  c.base_digest = base_inputs_digest(c.base, r.where("base"));
  // A resumed campaign must be the same campaign on the same base: the base file is named, not
  // copied, so its bytes and its model's are part of what identifies the campaign.
  c.digest = sha256_hex(c.resolved_text + "\nbase " + c.base_digest);
  return c;
}

}  // namespace

Campaign load_campaign(const std::string& path) {
  // The path and the name reach batch scripts, a printed scenario's comment and messages: one line.
  if (const std::string problem = control_character_problem(path); !problem.empty()) {
    throw Error("the campaign file's path " + problem + ": rename the file");
  }
  return read_campaign(load_yaml_mapping_file(path, "campaign"), path, true);
}

Campaign read_resolved_campaign(const std::string& resolved_text, const std::string& where) {
  YAML::Node root;
  try {
    root = YAML::Load(resolved_text);
  } catch (const YAML::Exception& e) {
    throw Error(where + ": malformed YAML: " + e.msg);
  }
  if (!root.IsMap()) throw Error(where + ": expected a mapping, got " + describe_yaml(root));
  return read_campaign(root, where, false);
}

}  // namespace cartpole
