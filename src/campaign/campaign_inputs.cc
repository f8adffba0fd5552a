#include "src/campaign/campaign_inputs.h"

#include <yaml-cpp/yaml.h>

#include <map>
#include <set>

#include <nlohmann/json.hpp>

#include "cartpole/core/error.h"
#include "src/core/number_format.h"
#include "src/io/file_digest.h"
#include "src/scenario/scenario.h"
#include "src/config/yaml_reader.h"
#include "src/campaign/distribution_registry.h"

namespace cartpole {
namespace {

// A value the axis can take: its first listed value, else the distribution's centre, else the
// search bracket's lower end.
std::string sample_value(const CampaignAxis& axis) {
  switch (axis.kind) {
    case AxisKind::values: return axis.values.front();
    case AxisKind::random: return axis.distribution->centre();
    case AxisKind::search: return format_double(axis.lower);
  }
  return "";
}

// Each listed value that is not a number is loaded once with the base (~1 ms each): a campaign
// lists a handful, and the bound keeps a hostile list of a million strings from taking an hour.
constexpr int kMaxValuesLoaded = 1000;

// A number or a boolean names no file: loading the base with each of a linspace's million numbers
// would take minutes and find nothing.
bool names_no_file(const std::string& text) {
  YAML::Node node;
  try {
    node = YAML::Load(text);
  } catch (const YAML::Exception&) {
    return false;
  }
  if (!node.IsScalar()) return false;
  double number = 0.0;
  bool flag = false;
  return YAML::convert<double>::decode(node, number) || YAML::convert<bool>::decode(node, flag);
}

// The node at a --set key path ("a.b[2].c") of a resolved scenario; an undefined node when absent.
// (reset() rebinds a node; assigning one would overwrite what it refers to.)
YAML::Node node_at(const YAML::Node& root, const std::string& key) {
  YAML::Node node;
  node.reset(root);
  size_t at = 0;
  while (at <= key.size()) {
    const size_t end = key.find_first_of(".[", at);
    const std::string name = key.substr(at, end == std::string::npos ? std::string::npos : end - at);
    if (!name.empty()) {
      const YAML::Node& here = node;
      if (!here.IsMap() || !here[name]) return YAML::Node(YAML::NodeType::Undefined);
      node.reset(here[name]);
    }
    if (end == std::string::npos) break;
    if (key[end] == '[') {
      const size_t close = key.find(']', end);
      const YAML::Node& here = node;
      if (close == std::string::npos || !here.IsSequence()) return YAML::Node(YAML::NodeType::Undefined);
      const size_t index = std::stoul(key.substr(end + 1, close - end - 1));
      if (index >= here.size()) return YAML::Node(YAML::NodeType::Undefined);
      node.reset(here[index]);
      at = close + 1;
      if (at < key.size() && key[at] == '.') ++at;
    } else {
      at = end + 1;
    }
  }
  return node;
}

// A search axis bisects a number: its key must hold one in the scenario (after the override of
// its lower end, so that a key the base leaves out is there).
void require_numeric_key(const CampaignAxis& axis, const CompiledScenario& scenario) {
  YAML::Node node;
  try {
    node = node_at(YAML::Load(scenario.resolved_yaml()), axis.key);
  } catch (const std::exception&) {
    return;  // an index that is not a number: the override was refused before this
  }
  double number = 0.0;
  if (node.IsDefined() && !(node.IsScalar() && YAML::convert<double>::decode(node, number))) {
    YAML::Emitter text;
    text << YAML::Flow << node;
    throw Error(axis.location, "search '" + axis.key + "': expected a key that holds a number, but the base scenario's "
                "is " + (node.IsScalar() ? "'" + std::string(text.c_str()) + "'" : describe_yaml(node)) +
                ", which a bisection cannot halve");
  }
}

std::string overlap_kind(const std::string& a, const std::string& b) {
  return a == b ? "is" : "overlaps";
}

}  // namespace

bool keys_overlap(const std::string& a, const std::string& b) {
  const std::string& shorter = a.size() <= b.size() ? a : b;
  const std::string& longer = a.size() <= b.size() ? b : a;
  if (longer.compare(0, shorter.size(), shorter) != 0) return false;
  return longer.size() == shorter.size() || longer[shorter.size()] == '.' || longer[shorter.size()] == '[';
}

std::vector<InputFile> check_against_base(Campaign& c, const std::string& base_where,
                                          const std::string& compare_where) {
  std::vector<std::string> compare_overrides;
  for (const auto& [key, value] : c.compare) compare_overrides.push_back(key + "=" + value);
  // A compare key over a varied one replaces the axis value in the second configuration (or the
  // axis value replaces the compare's): those runs would not be what the row records.
  for (const auto& [key, value] : c.compare) {
    for (const CampaignAxis& axis : c.axes) {
      if (keys_overlap(key, axis.key)) {
        throw Error(compare_where + "." + key + ": the compare key " + overlap_kind(key, axis.key) + " axis '" +
                    axis.key + "' (" + axis.where + "): one would override the other in the compare runs, which "
                    "would then not run the value their row records; compare a key the axes do not vary");
      }
    }
  }
  // A --set key that an axis varies would be replaced by the axis value in every run: refused, so
  // that the command line never states a value no run has.
  for (const std::string& assignment : c.base_overrides) {
    const std::string key = assignment.substr(0, assignment.find('='));
    for (const CampaignAxis& axis : c.axes) {
      if (keys_overlap(key, axis.key)) {
        throw Error("--set " + assignment + ": the key " + overlap_kind(key, axis.key) + " axis '" + axis.key +
                    "' (" + axis.where + "), whose values would replace it in every run; set a key the axes do "
                    "not vary");
      }
    }
  }
  std::set<std::string> files;
  int values_loaded = 0;
  const auto add_files = [&](const Scenario& scenario) {
    for (const std::string& file : scenario_input_files(scenario)) files.insert(file);
    c.controller_types.insert(scenario.controller_type);
  };
  try {
    c.base_scenario = std::make_shared<const CompiledScenario>(compile_scenario(c.base, c.base_overrides));
    add_files(c.base_scenario->scenario());
  } catch (const Error& e) {
    throw Error(base_where + (c.base_overrides.empty() ? ": the base scenario alone: " : ": the base scenario with --set: ") +
                e.what());
  }
  for (const CampaignAxis& axis : c.axes) {
    if (axis.kind == AxisKind::search) require_numeric_key(axis, *c.base_scenario);
    const std::string value = sample_value(axis);
    const std::string override = axis.key + "=" + value;
    try {
      add_files(c.compile_run({override}).scenario());
    } catch (const Error& e) {
      throw Error(axis.location, "vary '" + axis.key + "' = " + value + " on the base scenario: " + e.what());
    }
    if (c.has_compare()) {
      std::vector<std::string> overrides{override};
      overrides.insert(overrides.end(), compare_overrides.begin(), compare_overrides.end());
      try {
        c.compile_run(overrides);
      } catch (const Error& e) {
        throw Error(axis.location, "vary '" + axis.key + "' = " + value + " with the compare configuration (" +
                    compare_where + "): " + e.what());
      }
    }
    // Every other value that may name a file: a model, a nominal URDF or a plugin read by some run.
    std::set<std::string> seen{value};
    for (const std::string& other : axis.random() ? axis.distribution->listed_values() : axis.values) {
      if (!seen.insert(other).second || names_no_file(other)) continue;
      if (++values_loaded > kMaxValuesLoaded) {
        throw Error(axis.location, "axis '" + axis.key + "': the campaign lists more than " +
                    std::to_string(kMaxValuesLoaded) + " distinct values that are not numbers; each is loaded with "
                    "the base scenario when the campaign loads (it may name a model, a nominal URDF or a plugin its "
                    "runs read)");
      }
      try {
        add_files(c.compile_run({axis.key + "=" + other}).scenario());
      } catch (const Error& e) {
        throw Error(axis.location, "vary '" + axis.key + "' = " + other + " on the base scenario: " + e.what());
      }
    }
  }
  if (c.has_compare()) {
    try {
      add_files(c.compile_run(compare_overrides).scenario());
    } catch (const Error& e) {
      throw Error(compare_where + ": compare on the base scenario: " + e.what());
    }
  }
  std::vector<InputFile> inputs;
  for (const std::string& file : files) inputs.push_back({file, sha256_hex_of_file(file)});
  return inputs;
}

std::string Campaign::input_files_json() const {
  nlohmann::json list = nlohmann::json::array();
  for (const InputFile& input : input_files) list.push_back({input.sha256, input.path});
  return list.dump();
}

std::string changed_input_file(const Campaign& campaign, const std::string& recorded_json) {
  std::map<std::string, std::string> then, now;
  try {
    const nlohmann::json recorded = nlohmann::json::parse(recorded_json);
    for (const nlohmann::json& entry : recorded) then[entry.at(1).get<std::string>()] = entry.at(0).get<std::string>();
  } catch (const nlohmann::json::exception&) {
    return "the record of its input files is not readable";
  }
  for (const InputFile& file : campaign.input_files) now[file.path] = file.sha256;
  for (const auto& [path, sha] : now) {
    const auto earlier = then.find(path);
    if (earlier == then.end()) return path + " is read now and was not then";
    if (earlier->second != sha) {
      return path + " has changed (SHA-256 " + earlier->second.substr(0, 12) + "... then, " + sha.substr(0, 12) +
             "... now)";
    }
  }
  for (const auto& [path, sha] : then) {
    if (now.count(path) == 0) return path + " was read then and is not now";
  }
  return "";
}

}  // namespace cartpole
