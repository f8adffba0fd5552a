// Reads one YAML mapping of a scenario field by field. Every read names its key, so an error can
// say where and what: "scenarios/x.yaml:12: controller.rate_hz: expected a positive number, got
// 'abc'". Keys that were never read are errors with a "did you mean" hint (finish()). Each value
// read, defaults included, is copied into a `resolved` tree: that tree is the fully resolved
// scenario written beside a run's outputs.
#pragma once

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <algorithm>
#include <limits>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "cartpole/core/error.h"
#include "cartpole/core/parameters.h"

namespace cartpole {

// Where the YAML came from: the file, and the keys that --set replaced on the command line.
struct YamlSource {
  std::string file;
  std::set<std::string> command_line_keys;  // full dotted paths
};

// A FieldSource: the field tables of engines, disturbance kinds and sections read through it.
class YamlReader final : public FieldSource {
 public:
  // `node` must be a mapping or undefined/null (read as empty); `path` is its dotted key path
  // ("" for the root); `resolved` receives the values read.
  YamlReader(YAML::Node node, std::string path, std::shared_ptr<const YamlSource> source,
             YAML::Node resolved);

  bool has(const std::string& key) const override;

  double number(const std::string& key, std::optional<double> default_value,
                Domain domain = Domain::any, const std::string& unit = "") override;
  // An integer in [min_value, max_value]; callers that store it in an int pass an int bound.
  long long integer(const std::string& key, std::optional<long long> default_value,
                    long long min_value = std::numeric_limits<long long>::min(),
                    long long max_value = std::numeric_limits<long long>::max()) override;
  bool boolean(const std::string& key, std::optional<bool> default_value) override;
  std::string text(const std::string& key, std::optional<std::string> default_value) override;
  // A string that must be one of `choices`.
  std::string choice(const std::string& key, const std::vector<std::string>& choices,
                     std::optional<std::string> default_value) override;
  Eigen::Vector3d vector3(const std::string& key, std::optional<Eigen::Vector3d> default_value,
                          const std::string& unit = "") override;
  std::vector<double> numbers(const std::string& key, std::optional<std::vector<double>> default_value);

  // A nested mapping (absent: an empty one, so its fields take their defaults).
  YamlReader mapping(const std::string& key);
  // A sequence of mappings, one reader each (absent: empty).
  std::vector<YamlReader> sequence_of_mappings(const std::string& key);

  // The raw node of a key (marked as read; absent: undefined node); record its resolved value
  // with set_resolved(). For structured values the typed readers do not cover.
  YAML::Node raw(const std::string& key);
  void set_resolved(const std::string& key, const YAML::Node& value);
  // Keys not read so far, in file order, marked as read: for open-ended sections (controller
  // parameters handed to the controller's own field table).
  std::vector<std::pair<std::string, YAML::Node>> take_remaining();

  // Throws for the first key not in `keys` (with a "did you mean"): call it before reading when a
  // misspelled key would otherwise surface as a missing required one.
  void require_known_keys(const std::vector<std::string>& keys) const;

  // Throws for every key of this mapping that no read asked for.
  void finish() const;

  // Where a key's value was written: file, line (of the value, else of this mapping) and the
  // dotted key; key "--set path.key" when it came from the command line.
  SourceLocation location(const std::string& key) const override;
  // Throws cartpole::Error at location(key); `hint` as Error takes it (a "did you mean").
  [[noreturn]] void fail(const std::string& key, const std::string& message, const std::string& hint = {}) const override;

  const std::string& path() const { return path_; }
  const YamlSource& source() const { return *source_; }

 private:
  std::string full_key(const std::string& key) const;
  // Where a key of this mapping is written (the key's own line): for unknown keys.
  SourceLocation key_location(const YAML::Node& key_node) const;
  YAML::Node lookup(const std::string& key);

  YAML::Node node_;
  std::string path_;
  std::shared_ptr<const YamlSource> source_;
  YAML::Node resolved_;
  std::shared_ptr<std::set<std::string>> read_keys_;
  std::shared_ptr<std::vector<std::string>> known_keys_;
};

// A key that appears twice in one mapping. yaml-cpp keeps both entries and a lookup returns the
// first, so a later value would be silently ignored: loaders refuse the file instead.
struct DuplicateKey {
  std::string path;  // full key path of the repeated key: "controller.k1", "disturbances[0].phi"
  std::string key;   // the key as written
  int line = 0;      // 1-based line of the repeat (0 when the node has no mark)
  int first_line = 0;
};
// The first duplicate key anywhere in the tree under `node` (`path` is its own key path), in file
// order. Throws cartpole::Error naming `file` when anchors and aliases expand the tree beyond a
// million nodes (a scenario has a few hundred; the limit keeps an alias bomb from running forever).
std::optional<DuplicateKey> find_duplicate_key(const YAML::Node& node, const std::string& file,
                                               const std::string& path = "");
// Throws cartpole::Error "file:line: path: duplicate key 'x' (first at line N)" for the first one.
void require_unique_keys(const YAML::Node& node, const std::string& file);

// Reads a YAML file whose top is a mapping (a scenario, a campaign): throws cartpole::Error
// "PATH: cannot open <what> file ...", "PATH:LINE:COLUMN: malformed YAML: ...", "PATH: expected a
// mapping of <what> keys at the top, got ...", or the first duplicate key (require_unique_keys).
YAML::Node load_yaml_mapping_file(const std::string& path, const std::string& what);
// The same for a file's `contents` already read (`path` names it in messages).
YAML::Node parse_yaml_mapping(const std::string& contents, const std::string& path, const std::string& what);

// Describes a YAML scalar for messages: "'abc'", "a mapping", "a sequence", "nothing".
std::string describe_yaml(const YAML::Node& node);

}  // namespace cartpole
