// Named parameters as a scenario writes them, and the field descriptions every registry publishes
// (for `cartpole list`, the docs and "did you mean" errors).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "cartpole/core/name_lists.h"
#include "cartpole/core/error.h"

namespace cartpole {

// One `<section>.<name>: <value>` entry of a scenario, as text. Sequences arrive in the field
// tables' text form (rows ';', entries ','). `where` is "file:line: section.name" for messages,
// `location` the same place as data (the scenario reader sets both): an error about a field
// inside the value (a controller field) is restated at location.with_key(field key).
struct Parameter {
  std::string name;
  std::string text;
  std::string where;
  SourceLocation location = {};  // defaulted: {name, text, where} still initializes a Parameter
};

// A field of a registered extension.
struct FieldInfo {
  std::string name;
  std::string unit;                         // SI unit, "1" dimensionless, "" non-numeric
  std::optional<std::string> default_text;  // nullopt: required
  std::string description;
};

// The parameter named `name`, or null.
inline const Parameter* find_parameter(const std::vector<Parameter>& parameters, const std::string& name) {
  for (const Parameter& p : parameters) {
    if (p.name == name) return &p;
  }
  return nullptr;
}

// The value of parameter `name` (or `default_value` when absent), which must be one of `choices`.
inline std::string choice_parameter(const std::vector<Parameter>& parameters, const std::string& name,
                                    const std::vector<std::string>& choices, const std::string& default_value) {
  const Parameter* p = find_parameter(parameters, name);
  if (p == nullptr) return default_value;
  for (const std::string& c : choices) {
    if (c == p->text) return c;
  }
  const std::string listed = join(choices, " | ");
  throw Error(p->location, "expected one of " + listed + ", got '" + p->text + "'", did_you_mean_hint(p->text, choices));
}

}  // namespace cartpole
