#include "cartpole/campaign/campaign_file.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <memory>

#include "cartpole/config/yaml_reader.h"
#include "cartpole/core/did_you_mean.h"
#include "cartpole/core/error.h"
#include "cartpole/core/number_format.h"
#include "cartpole/io/file_digest.h"
#include "cartpole/metrics/metric_registry.h"
#include "cartpole/scenario/scenario.h"

namespace cartpole {
namespace fs = std::filesystem;
namespace {

// A campaign of more runs than this is a typo, not a plan (1e8 runs of 10 s is years of CPU).
constexpr long long kMaxRuns = 100'000'000;
constexpr long long kMaxAxisValues = 1'000'000;

std::string yaml_text(const YAML::Node& node) {
  YAML::Emitter out;
  out << YAML::Flow << node;
  return out.c_str();
}

std::vector<std::string> spaced_values(YamlReader& spec, const std::string& key, bool logarithmic) {
  YamlReader range = spec.mapping(key);
  const double start = range.number("start", std::nullopt, logarithmic ? Domain::positive : Domain::any);
  const double stop = range.number("stop", std::nullopt, logarithmic ? Domain::positive : Domain::any);
  const long long count = range.integer("count", std::nullopt, 1, kMaxAxisValues);
  range.finish();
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

CampaignAxis read_axis(YamlReader& spec) {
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
    for (const YAML::Node& value : list) axis.values.push_back(yaml_text(value));
    axis.kind = kind == "values" ? AxisKind::values : AxisKind::choice;
    spec.set_resolved(kind, list);
  } else if (kind == "linspace" || kind == "logspace") {
    axis.values = spaced_values(spec, kind, kind == "logspace");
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
    const std::vector<std::string> known = {"completed", "fell", "diverged", "track_limit", "interrupted"};
    std::vector<std::string> list;
    auto add = [&](const YAML::Node& node) {
      if (!node.IsScalar()) pass.fail("status", "expected a run status, got " + describe_yaml(node));
      if (std::find(known.begin(), known.end(), node.Scalar()) == known.end()) {
        pass.fail("status", "unknown run status '" + node.Scalar() + "'" + did_you_mean(node.Scalar(), known) +
                                "; statuses: completed, fell, diverged, track_limit, interrupted");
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

}  // namespace

long long Campaign::grid_points() const {
  long long points = 1;
  for (const CampaignAxis& axis : axes) {
    if (axis.grid()) points *= static_cast<long long>(axis.values.size());
  }
  return points;
}

long long Campaign::runs() const { return grid_points() * std::max<long long>(samples, 1); }

Campaign load_campaign(const std::string& path) {
  const YAML::Node root = load_yaml_mapping_file(path, "campaign");
  auto source = std::make_shared<YamlSource>();
  source->file = path;
  YAML::Node resolved(YAML::NodeType::Map);
  YamlReader r(root, "", source, resolved);
  r.require_known_keys({"name", "description", "base", "seed", "vary", "samples", "pass", "compare"});

  Campaign c;
  c.file = path;
  c.name = r.text("name", fs::path(path).stem().string());
  c.description = r.text("description", "");
  const std::string base = r.text("base", std::nullopt);
  const fs::path base_path = fs::path(base).is_absolute() ? fs::path(base) : fs::path(path).parent_path() / base;
  std::error_code error;
  if (!fs::is_regular_file(base_path, error)) r.fail("base", "no scenario file at '" + base_path.string() + "'");
  c.base = fs::absolute(base_path).lexically_normal().string();
  resolved["base"] = c.base;
  c.seed = static_cast<std::uint64_t>(r.integer("seed", std::nullopt, 0));
  for (YamlReader& spec : r.sequence_of_mappings("vary")) c.axes.push_back(read_axis(spec));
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
  c.digest = sha256_hex(c.resolved_text);
  return c;
}

}  // namespace cartpole
