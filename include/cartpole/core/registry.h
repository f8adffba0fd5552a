// A table of extensions by name (architecture: one table per kind, read by every consumer). Entry
// is any struct with a `std::string name`. Lookups happen when objects are built, never per step.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "cartpole/core/name_lists.h"
#include "cartpole/core/error.h"

namespace cartpole {

// Names of extensions and telemetry channels: a lowercase ASCII letter, then a-z, 0-9 or '_'.
inline bool is_snake_case_ascii(const std::string& name) {
  if (name.empty() || name[0] < 'a' || name[0] > 'z') return false;
  for (char c : name) {
    if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_')) return false;
  }
  return true;
}

template <class Entry>
class Registry {
 public:
  // `kind` names the entries in messages: "controller type", "plant engine", ...
  explicit Registry(std::string kind) : kind_(std::move(kind)) {}

  // Throws cartpole::Error if the name is not snake_case ASCII or is taken.
  void add(Entry entry) {
    if (!is_snake_case_ascii(entry.name)) {
      throw Error(kind_ + " registry: names must be snake_case ASCII (a-z, 0-9, _), got '" + entry.name + "'");
    }
    if (find(entry.name) != nullptr) {
      throw Error(kind_ + " registry: '" + entry.name + "' is already registered");
    }
    entries_.push_back(std::move(entry));
  }

  const Entry* find(const std::string& name) const {
    for (const Entry& entry : entries_) {
      if (entry.name == name) return &entry;
    }
    return nullptr;
  }

  // Throws "<where>: unknown <kind> 'x' (did you mean 'y'?); registered: a, b" when absent.
  const Entry& get(const std::string& name, const std::string& where) const {
    if (const Entry* entry = find(name)) return *entry;
    throw Error(where + ": unknown " + kind_ + " '" + name + "'" + did_you_mean(name, names()) +
                "; registered: " + join(names()));
  }

  // The same, located: "<file:line: key>: unknown <kind> 'x' (did you mean 'y'?); registered: a, b",
  // with the location and hint as data for `--error-format json`.
  const Entry& get(const std::string& name, const SourceLocation& at) const {
    if (const Entry* entry = find(name)) return *entry;
    throw Error(at, "unknown " + kind_ + " '" + name + "'", did_you_mean_hint(name, names()), "; registered: " + join(names()));
  }
  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const Entry& entry : entries_) out.push_back(entry.name);
    return out;
  }
  const std::vector<Entry>& entries() const { return entries_; }

 private:
  std::string kind_;
  std::vector<Entry> entries_;
};

}  // namespace cartpole
