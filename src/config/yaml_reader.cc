#include "src/config/yaml_reader.h"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/parser.h>

#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <vector>

#include "cartpole/core/error.h"
#include "src/core/input_file.h"
#include "src/core/number_format.h"
#include "cartpole/core/name_lists.h"

namespace cartpole {

namespace {
// Absent keys, "key:" with no value and "key: ~" all mean "not given".
bool absent(const YAML::Node& node) { return !node.IsDefined() || node.IsNull(); }
// Numbers go into the resolved tree in shortest round-trip form (9.8, not 9.8000000000000007).
YAML::Node yaml_number(double v) {
  if (std::isinf(v)) return YAML::Node(v > 0 ? ".inf" : "-.inf");
  return YAML::Node(format_double(v));
}
}  // namespace

namespace {

constexpr long long kMaxNodesWalked = 1'000'000;
// A scenario nests a few levels; an alias inside the node it names (`a: &s [*s]`) nests forever,
// and every later walk of the tree would recurse until the stack ran out.
constexpr int kMaxDepth = 64;

std::optional<DuplicateKey> find_duplicate(const YAML::Node& node, const std::string& file,
                                           const std::string& path, long long& walked, int depth) {
  const auto line_of = [](const YAML::Node& n) { return n.Mark().is_null() ? 0 : n.Mark().line + 1; };
  if (++walked > kMaxNodesWalked) {
    throw Error(file + ": the YAML expands to more than " + std::to_string(kMaxNodesWalked) +
                " nodes (anchors and aliases?); a scenario is a few hundred");
  }
  if (depth > kMaxDepth) {
    const int line = line_of(node);
    throw Error(SourceLocation{file, line, 0, path.substr(0, 80) + (path.size() > 80 ? "..." : ""), ""},
                "nested more than " + std::to_string(kMaxDepth) + " levels deep (an alias inside the node it names?)");
  }
  if (node.IsSequence()) {
    for (size_t i = 0; i < node.size(); ++i) {
      if (auto found = find_duplicate(node[i], file, path + "[" + std::to_string(i) + "]", walked, depth + 1)) {
        return found;
      }
    }
  } else if (node.IsMap()) {
    std::vector<std::pair<std::string, int>> seen;  // key text, line; mappings are small
    for (const auto& entry : node) {
      // A non-scalar key is not dumped: it may hold an alias of itself.
      const std::string key = entry.first.IsScalar() ? entry.first.Scalar() : std::string("(a non-scalar key)");
      const std::string full = path.empty() ? key : path + "." + key;
      for (const auto& [other, other_line] : seen) {
        if (other == key) return DuplicateKey{full, key, line_of(entry.first), other_line};
      }
      seen.emplace_back(key, line_of(entry.first));
      if (auto found = find_duplicate(entry.second, file, full, walked, depth + 1)) return found;
    }
  }
  return std::nullopt;
}

}  // namespace

std::optional<DuplicateKey> find_duplicate_key(const YAML::Node& node, const std::string& file,
                                               const std::string& path) {
  long long walked = 0;
  return find_duplicate(node, file, path, walked, 0);
}

void require_unique_keys(const YAML::Node& node, const std::string& file) {
  const std::optional<DuplicateKey> d = find_duplicate_key(node, file);
  if (!d) return;
  throw Error(SourceLocation{file, d->line, 0, d->path, ""},
              "duplicate key '" + d->key + "' (first at line " + std::to_string(d->first_line) + ")");
}

std::string describe_yaml(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "nothing";
  if (node.IsMap()) return "a mapping";
  if (node.IsSequence()) return "a sequence";
  return "'" + node.Scalar() + "'";
}

YamlReader::YamlReader(YAML::Node node, std::string path, std::shared_ptr<const YamlSource> source,
                       YAML::Node resolved)
    : node_(std::move(node)),
      path_(std::move(path)),
      source_(std::move(source)),
      resolved_(std::move(resolved)),
      read_keys_(std::make_shared<std::set<std::string>>()),
      known_keys_(std::make_shared<std::vector<std::string>>()) {
  if (node_.IsDefined() && !node_.IsNull() && !node_.IsMap()) {
    SourceLocation at;
    at.file = source_->file;
    if (!node_.Mark().is_null()) at.line = node_.Mark().line + 1;
    at.key = path_.empty() ? "scenario" : path_;
    throw Error(at, "expected a mapping of keys, got " + describe_yaml(node_));
  }
}

std::string YamlReader::full_key(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

SourceLocation YamlReader::location(const std::string& key) const {
  const std::string full = full_key(key);
  SourceLocation at;
  at.file = source_->file;
  if (source_->command_line_keys.count(full) != 0) {
    at.key = "--set " + full;
    return at;
  }
  // Inside a value given whole on the command line (--set disturbances=[...]): its line in the
  // file would be the override text's, so the --set key names it instead.
  for (size_t end = full.find_first_of(".["); end != std::string::npos; end = full.find_first_of(".[", end + 1)) {
    const std::string prefix = full.substr(0, end);
    if (source_->command_line_keys.count(prefix) != 0) {
      at.via = "--set " + prefix;
      at.key = full;
      return at;
    }
  }
  // Copy-construct: assigning a missing key's (invalid) node would throw.
  const YAML::Node value = node_.IsMap() ? node_[key] : YAML::Node();
  const YAML::Mark mark = value.IsDefined() ? value.Mark() : node_.Mark();
  if (!mark.is_null() && (value.IsDefined() || node_.IsMap())) at.line = mark.line + 1;
  at.key = full;
  return at;
}

SourceLocation YamlReader::key_location(const YAML::Node& key_node) const {
  const std::string full = full_key(key_node.Scalar());
  SourceLocation at;
  at.file = source_->file;
  if (source_->command_line_keys.count(full) != 0) {
    at.key = "--set " + full;
  } else {
    at.line = key_node.Mark().line + 1;
    at.key = full;
  }
  return at;
}

void YamlReader::fail(const std::string& key, const std::string& message, const std::string& hint) const {
  throw Error(location(key), message, hint);
}

bool YamlReader::has(const std::string& key) const {
  return node_.IsMap() && node_[key].IsDefined() && !node_[key].IsNull();
}

YAML::Node YamlReader::lookup(const std::string& key) {
  known_keys_->push_back(key);
  read_keys_->insert(key);
  if (!node_.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
  YAML::Node value = node_[key];
  return absent(value) ? YAML::Node(YAML::NodeType::Undefined) : value;
}

double YamlReader::number(const std::string& key, std::optional<double> default_value, Domain domain,
                          const std::string& unit) {
  const YAML::Node value = lookup(key);
  const std::string expected = domain_text(domain) + (unit.empty() ? "" : " [" + unit + "]");
  double v = 0.0;
  if (!value.IsDefined()) {
    if (!default_value) fail(key, "required: expected " + expected + ", got nothing");
    v = *default_value;
  } else {
    if (!value.IsScalar()) fail(key, "expected " + expected + ", got " + describe_yaml(value));
    try {
      v = value.as<double>();
    } catch (const YAML::Exception&) {
      fail(key, "expected " + expected + ", got " + describe_yaml(value));
    }
    if (!in_domain(v, domain)) fail(key, "expected " + expected + ", got " + describe_yaml(value));
  }
  resolved_[key] = yaml_number(v);
  return v;
}

long long YamlReader::integer(const std::string& key, std::optional<long long> default_value,
                              long long min_value, long long max_value) {
  const YAML::Node value = lookup(key);
  const std::string expected = integer_text(min_value, max_value);
  long long v = 0;
  if (!value.IsDefined()) {
    if (!default_value) fail(key, "required: expected " + expected + ", got nothing");
    v = *default_value;
  } else {
    if (!value.IsScalar()) fail(key, "expected " + expected + ", got " + describe_yaml(value));
    // Decimal digits only, parsed here: yaml-cpp reads 010 as octal 8 and 0x10 as 16 (YAML 1.1),
    // YAML 1.2 reads 010 as 10, and a number key (double) reads neither; no reading is guessed.
    const std::string& text = value.Scalar();
    const size_t digits = text.find_first_not_of("+-") == 1 ? 1 : 0;
    if (text.size() > digits + 1 && text[digits] == '0' && std::isdigit(static_cast<unsigned char>(text[digits + 1]))) {
      fail(key, "expected " + expected + " in decimal, got " + describe_yaml(value) +
                    " (a leading zero is octal in YAML 1.1 and decimal in YAML 1.2: write it without)");
    }
    if (text.size() > digits + 1 && text[digits] == '0' && std::isalpha(static_cast<unsigned char>(text[digits + 1]))) {
      fail(key, "expected " + expected + " in decimal, got " + describe_yaml(value));
    }
    const char* first = text.data() + (digits == 1 && text[0] == '+' ? 1 : 0);
    const auto [end, error] = std::from_chars(first, text.data() + text.size(), v);
    if (error == std::errc::result_out_of_range) {
      fail(key, "expected " + expected + ", got " + describe_yaml(value) + " (beyond a 64-bit integer)");
    }
    if (error != std::errc() || end != text.data() + text.size()) {
      fail(key, "expected " + expected + ", got " + describe_yaml(value));
    }
    if (v < min_value || v > max_value) fail(key, "expected " + expected + ", got " + describe_yaml(value));
  }
  resolved_[key] = v;
  return v;
}

bool YamlReader::boolean(const std::string& key, std::optional<bool> default_value) {
  const YAML::Node value = lookup(key);
  bool v = false;
  if (!value.IsDefined()) {
    if (!default_value) fail(key, "required: expected true or false, got nothing");
    v = *default_value;
  } else {
    try {
      v = value.as<bool>();
    } catch (const YAML::Exception&) {
      fail(key, "expected true or false, got " + describe_yaml(value));
    }
  }
  resolved_[key] = v;
  return v;
}

std::string YamlReader::text(const std::string& key, std::optional<std::string> default_value) {
  const YAML::Node value = lookup(key);
  std::string v;
  if (!value.IsDefined()) {
    if (!default_value) fail(key, "required: expected a string, got nothing");
    v = *default_value;
  } else {
    if (!value.IsScalar()) fail(key, "expected a string, got " + describe_yaml(value));
    v = value.Scalar();
  }
  resolved_[key] = v;
  return v;
}

std::string YamlReader::choice(const std::string& key, const std::vector<std::string>& choices,
                               std::optional<std::string> default_value) {
  const std::string list = join(choices, " | ");
  const YAML::Node value = lookup(key);
  if (!value.IsDefined() && !default_value) fail(key, "required: expected one of " + list + ", got nothing");
  if (value.IsDefined() && !value.IsScalar()) {
    fail(key, "expected one of " + list + ", got " + describe_yaml(value));
  }
  const std::string v = value.IsDefined() ? value.Scalar() : *default_value;
  if (std::find(choices.begin(), choices.end(), v) == choices.end()) {
    fail(key, "expected one of " + list + ", got '" + v + "'", did_you_mean_hint(v, choices));
  }
  resolved_[key] = v;
  return v;
}

Eigen::Vector3d YamlReader::vector3(const std::string& key, std::optional<Eigen::Vector3d> default_value,
                                    const std::string& unit) {
  const YAML::Node value = lookup(key);
  const std::string expected = "a list of 3 numbers" + (unit.empty() ? "" : " [" + unit + "]");
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  if (!value.IsDefined()) {
    if (!default_value) fail(key, "required: expected " + expected + ", got nothing");
    v = *default_value;
  } else {
    if (!value.IsSequence() || value.size() != 3) {
      fail(key, "expected " + expected + ", got " +
                    (value.IsSequence() ? std::to_string(value.size()) + " entries" : describe_yaml(value)));
    }
    for (size_t i = 0; i < 3; ++i) {
      try {
        v[static_cast<Eigen::Index>(i)] = value[i].as<double>();
      } catch (const YAML::Exception&) {
        fail(key, "expected " + expected + ", got " + describe_yaml(value[i]) + " at entry " +
                      std::to_string(i));
      }
      if (!std::isfinite(v[static_cast<Eigen::Index>(i)])) {
        fail(key, "expected finite numbers, got " + describe_yaml(value[i]) + " at entry " + std::to_string(i));
      }
    }
  }
  YAML::Node out(YAML::NodeType::Sequence);
  out.SetStyle(YAML::EmitterStyle::Flow);
  for (int i = 0; i < 3; ++i) out.push_back(yaml_number(v[i]));
  resolved_[key] = out;
  return v;
}

std::vector<double> YamlReader::numbers(const std::string& key,
                                        std::optional<std::vector<double>> default_value) {
  const YAML::Node value = lookup(key);
  std::vector<double> v;
  if (!value.IsDefined()) {
    if (!default_value) fail(key, "required: expected a list of numbers, got nothing");
    v = *default_value;
  } else {
    if (!value.IsSequence()) fail(key, "expected a list of numbers, got " + describe_yaml(value));
    for (size_t i = 0; i < value.size(); ++i) {
      try {
        v.push_back(value[i].as<double>());
      } catch (const YAML::Exception&) {
        fail(key, "expected a list of numbers, got " + describe_yaml(value[i]) + " at entry " +
                      std::to_string(i));
      }
    }
  }
  YAML::Node out(YAML::NodeType::Sequence);
  out.SetStyle(YAML::EmitterStyle::Flow);
  for (double d : v) out.push_back(yaml_number(d));
  resolved_[key] = out;
  return v;
}

YamlReader YamlReader::mapping(const std::string& key) {
  const YAML::Node value = lookup(key);
  if (!absent(value) && !value.IsMap()) fail(key, "expected a mapping of keys, got " + describe_yaml(value));
  YAML::Node resolved_child = resolved_[key];
  if (!resolved_child.IsMap()) resolved_[key] = YAML::Node(YAML::NodeType::Map);
  return YamlReader(value, full_key(key), source_, resolved_[key]);
}

std::vector<YamlReader> YamlReader::sequence_of_mappings(const std::string& key) {
  const YAML::Node value = lookup(key);
  std::vector<YamlReader> readers;
  YAML::Node resolved_list(YAML::NodeType::Sequence);
  resolved_[key] = resolved_list;
  if (!value.IsDefined()) return readers;
  if (!value.IsSequence()) fail(key, "expected a list, got " + describe_yaml(value));
  for (size_t i = 0; i < value.size(); ++i) {
    YAML::Node entry(YAML::NodeType::Map);
    resolved_list.push_back(entry);
    readers.emplace_back(value[i], full_key(key) + "[" + std::to_string(i) + "]", source_,
                         resolved_list[i]);
  }
  return readers;
}

YAML::Node YamlReader::raw(const std::string& key) { return lookup(key); }

void YamlReader::set_resolved(const std::string& key, const YAML::Node& value) { resolved_[key] = value; }

std::vector<std::pair<std::string, YAML::Node>> YamlReader::take_remaining() {
  std::vector<std::pair<std::string, YAML::Node>> remaining;
  if (!node_.IsMap()) return remaining;
  for (const auto& entry : node_) {
    const std::string key = entry.first.Scalar();
    if (read_keys_->count(key) != 0) continue;
    read_keys_->insert(key);
    if (!absent(entry.second)) remaining.emplace_back(key, entry.second);
  }
  return remaining;
}

void YamlReader::require_known_keys(const std::vector<std::string>& keys) const {
  if (!node_.IsMap()) return;
  for (const auto& entry : node_) {
    const std::string key = entry.first.Scalar();
    if (std::find(keys.begin(), keys.end(), key) != keys.end()) continue;
    throw Error(key_location(entry.first), "unknown key", did_you_mean_hint(key, keys),
                "; known keys here: " + join(keys, ", "));
  }
}

void YamlReader::finish() const {
  if (!node_.IsMap()) return;
  for (const auto& entry : node_) {
    const std::string key = entry.first.Scalar();
    if (read_keys_->count(key) != 0) continue;
    throw Error(key_location(entry.first), "unknown key", did_you_mean_hint(key, *known_keys_),
                "; known keys here: " + join(*known_keys_, ", "));
  }
}

namespace {

// Records where a document's first node is, and whether it has any besides a lone null (an empty
// document: a trailing '---' or '...').
class FirstNodeOfDocument : public YAML::EventHandler {
 public:
  bool has_content() const { return content_; }
  const YAML::Mark& mark() const { return mark_; }
  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t) override { note(mark, depth_ > 0); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override { note(mark, true); }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t, const std::string&) override {
    note(mark, true);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    note(mark, true);
    ++depth_;
  }
  void OnSequenceEnd() override { --depth_; }
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    note(mark, true);
    ++depth_;
  }
  void OnMapEnd() override { --depth_; }

 private:
  void note(const YAML::Mark& mark, bool content) {
    if (content && !content_) mark_ = mark;
    content_ = content_ || content;
  }
  bool content_ = false;
  int depth_ = 0;
  YAML::Mark mark_ = YAML::Mark::null_mark();
};

// yaml-cpp 0.7 (Debian 12) returns an empty document forever on some malformed input (a lone ','
// after the first document; its YAML::LoadAll loops and allocates until memory runs out, fixed
// upstream in 2024): so the documents after the first are walked here, and a run of more empty
// ones than any file has is called malformed.
constexpr int kMaxEmptyDocuments = 1000;

}  // namespace

YAML::Node load_yaml_mapping_file(const std::string& path, const std::string& what) {
  return parse_yaml_mapping(read_input_file(path, what + " file"), path, what);
}

YAML::Node parse_yaml_mapping(const std::string& contents, const std::string& path, const std::string& what) {
  YAML::Node root;
  try {
    root = YAML::Load(contents);
    std::istringstream stream(contents);
    YAML::Parser parser(stream);
    FirstNodeOfDocument first;
    parser.HandleNextDocument(first);
    for (int empty = 0;; ++empty) {
      FirstNodeOfDocument next;
      if (!parser.HandleNextDocument(next)) break;
      if (next.has_content()) {
        throw Error(SourceLocation{path, next.mark().is_null() ? 0 : next.mark().line + 1, 0, "", ""},
                    "a second YAML document (after '---'): a " + what + " file holds one, and the rest would be ignored");
      }
      if (empty == kMaxEmptyDocuments) {
        throw Error(path + ": malformed YAML: the parser makes no progress (more than " +
                    std::to_string(kMaxEmptyDocuments) + " empty documents; a ',' at the start of a line?)");
      }
    }
  } catch (const YAML::ParserException& e) {
    throw Error(SourceLocation{path, e.mark.line + 1, e.mark.column + 1, "", ""}, "malformed YAML: " + e.msg);
  }
  if (!root.IsMap()) {
    throw Error(SourceLocation{path, 0, 0, "", ""}, "expected a mapping of " + what + " keys at the top, got " + describe_yaml(root));
  }
  require_unique_keys(root, path);
  return root;
}

}  // namespace cartpole
