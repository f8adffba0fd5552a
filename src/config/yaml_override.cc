#include "src/config/yaml_override.h"

#include <algorithm>
#include <cstdint>
#include <optional>
#include <vector>

#include "src/config/yaml_reader.h"
#include "cartpole/core/error.h"
#include "src/core/utf8.h"

namespace cartpole {
namespace {

// One step of a --set key path: a mapping key ("plant") or a list index ("[2]").
struct KeyPart {
  bool is_index = false;
  std::string name;   // the key, or the index as written ("[2]")
  size_t index = 0;   // SIZE_MAX when the digits overflow: no list has that entry
};

// Splits "a.b[2].c" into {a, b, [2], c}; `fail` throws for a malformed path (empty keys, an index
// that is not a whole number, brackets that do not pair).
template <typename Fail>
std::vector<KeyPart> split_key_path(const std::string& key, const Fail& fail) {
  std::vector<KeyPart> parts;
  bool need_name = true;  // at the start and after '.'
  size_t i = 0;
  while (i < key.size()) {
    const char c = key[i];
    if (c == '[') {
      if (parts.empty()) fail("the key path starts with an index; the top level is a mapping of keys");
      if (need_name) fail("empty key name before '[' in the key path");
      const size_t close = key.find(']', i);
      if (close == std::string::npos) fail("'[' without a closing ']' in the key path");
      const std::string digits = key.substr(i + 1, close - i - 1);
      if (digits.empty()) fail("empty index []: expected a list index such as [0]");
      if (!std::all_of(digits.begin(), digits.end(), [](char d) { return d >= '0' && d <= '9'; })) {
        fail("index [" + digits + "] is not a whole number >= 0");
      }
      KeyPart part{true, "[" + digits + "]", 0};
      for (char d : digits) {
        const size_t digit = static_cast<size_t>(d - '0');
        if (part.index > (SIZE_MAX - digit) / 10) {
          part.index = SIZE_MAX;
          break;
        }
        part.index = part.index * 10 + digit;
      }
      parts.push_back(part);
      i = close + 1;
      if (i < key.size() && key[i] != '.' && key[i] != '[') {
        fail("expected '.' or '[' after '" + key.substr(0, i) + "' in the key path");
      }
      need_name = false;
    } else if (c == '.') {
      if (need_name) fail("empty key name in the key path");
      need_name = true;
      ++i;
    } else if (c == ']') {
      fail("']' without an opening '[' in the key path");
    } else {
      const size_t stop = std::min(key.find_first_of(".[]", i), key.size());
      parts.push_back({false, key.substr(i, stop - i), 0});
      i = stop;
      need_name = false;
    }
  }
  if (need_name) fail("empty key name in the key path");
  return parts;
}

// Applies one --set override "key.path=value" to the tree; returns the normalized key path.
// Every malformed override is an Error naming it as "--set <assignment>".
}  // namespace

std::string apply_override(YAML::Node root, const std::string& file, const std::string& assignment) {
  const auto fail = [&](const std::string& message) {
    throw Error(file + ": --set " + assignment + ": " + message);
  };
  if (const std::optional<size_t> bad = first_invalid_utf8(assignment)) {
    fail("not UTF-8 text: byte " + std::to_string(*bad + 1) + " of the override");
  }
  const size_t eq = assignment.find('=');
  if (eq == std::string::npos) fail("expected key.path=value, got no '='");
  if (eq == 0) fail("expected key.path=value, got an empty key path");
  const std::string key = assignment.substr(0, eq);
  const std::string text = assignment.substr(eq + 1);
  // An empty value would load as null, which a scenario reads as "not given": the key would fall
  // back to its default without a word. Say so instead.
  if (text.find_first_not_of(" \t") == std::string::npos) {
    fail("expected key.path=value, got an empty value (for an empty string write " + key + "=\"\")");
  }
  YAML::Node value;
  try {
    value = YAML::Load(text);
  } catch (const YAML::Exception&) {
    value = YAML::Node(text);  // not YAML: take it as a plain string
  }
  if (const std::optional<DuplicateKey> d = find_duplicate_key(value, file + ": --set " + assignment)) {
    fail("duplicate key '" + d->key + "' in the value");
  }
  const std::vector<KeyPart> parts = split_key_path(key, fail);
  // Nodes are kept by copy construction: assigning one YAML::Node to another would overwrite the
  // node it refers to.
  std::vector<YAML::Node> chain{root};
  std::string path;  // normalized, up to the parent
  for (size_t i = 0; i < parts.size(); ++i) {
    YAML::Node parent = chain.back();
    const KeyPart& part = parts[i];
    const bool last = i + 1 == parts.size();
    const bool absent = !parent.IsDefined() || parent.IsNull();
    if (part.is_index) {
      if (parent.IsMap()) fail(path + " is a mapping of keys, not a list: " + part.name + " cannot select an entry");
      if (absent) fail("there is no list " + path + " to select entry " + part.name + " from");
      if (!parent.IsSequence()) fail(path + " is a value (" + describe_yaml(parent) + "), not a list");
      if (part.index >= parent.size()) {
        fail("there is no entry " + part.name + " to set: " + path + " has " + std::to_string(parent.size()) +
             (parent.size() == 1 ? " entry" : " entries"));
      }
      if (last) {
        parent[part.index] = value;
        break;
      }
      chain.push_back(parent[part.index]);
    } else {
      if (parent.IsSequence()) {
        fail(path + " is a list: select an entry by index, e.g. " + path + "[0]." + part.name);
      }
      if (!absent && !parent.IsMap()) {
        fail(path + " is a value (" + describe_yaml(parent) + "), not a mapping: '" + part.name +
             "' cannot be set inside it");
      }
      if (last) {
        parent[part.name] = value;
        break;
      }
      if (!parent[part.name].IsDefined() || parent[part.name].IsNull()) {
        // A missing mapping is created; a missing list is not (there is no entry to set).
        if (parts[i + 1].is_index) {
          fail("there is no entry " + parts[i + 1].name + " to set: " + (path.empty() ? "" : path + ".") + part.name +
               " is not in the scenario");
        }
        parent[part.name] = YAML::Node(YAML::NodeType::Map);
      }
      chain.push_back(parent[part.name]);
    }
    path += (path.empty() || part.is_index) ? part.name : "." + part.name;
  }
  std::string normalized;
  for (const KeyPart& part : parts) {
    normalized += (normalized.empty() || part.is_index) ? part.name : "." + part.name;
  }
  return normalized;
}

}  // namespace cartpole
