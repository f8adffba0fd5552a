// Controller configuration fields addressed by name. A scenario file sets
// `controller.<name>: <value>`; the scenario layer passes the value as text to set_config_field,
// which parses and stores it, or throws cartpole::Error naming the field, what was expected and
// what was found. Each controller's config publishes one table of its fields (name, unit,
// meaning, setter, getter), so the field names, their units and the resolved values written
// beside a run all come from one place. Range checks live in each config's validate().
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "cartpole/core/error.h"

namespace cartpole {

// Key prefix of controller fields in scenario files and in error messages.
inline constexpr std::string_view kControllerFieldPrefix = "controller.";

template <class Config>
struct ConfigField {
  std::string name;         // snake_case, the scenario key after "controller."
  std::string unit;         // SI unit, "1" for dimensionless, "" for non-numeric fields
  std::string description;  // meaning, with the paper's symbol where there is one
  std::function<void(Config&, std::string_view text)> set;
  std::function<std::string(const Config&)> get;
};

// Parsers for field text. `field` is the bare field name, used in the error message.
double parse_real_field(std::string_view field, std::string_view text);  // finite or not
std::int64_t parse_integer_field(std::string_view field, std::string_view text);
bool parse_bool_field(std::string_view field, std::string_view text);  // true/false
// "theta, theta_dot" -> {"theta", "theta_dot"}; no empty items.
std::vector<std::string> parse_name_list_field(std::string_view field, std::string_view text);
// Rows separated by ';', entries by ',' or blanks: "-1, -1; 0, 0" -> {{-1, -1}, {0, 0}}.
std::vector<std::vector<double>> parse_matrix_field(std::string_view field, std::string_view text);

// Formatting that parses back to the same value (shortest round-trip representation).
std::string format_real(double value);
std::string format_bool(bool value);
std::string format_name_list(const std::vector<std::string>& names);
std::string format_matrix(const std::vector<std::vector<double>>& rows);

// "controller.<field>: <what>" as a cartpole::Error.
[[noreturn]] void throw_field_error(std::string_view field, const std::string& what);
// Range checks for validate(): each throws naming the field, the unit and the value found.
void require_finite(std::string_view field, double value, std::string_view unit);
void require_positive(std::string_view field, double value, std::string_view unit);
void require_non_negative(std::string_view field, double value, std::string_view unit);

// Sets one field of `config` from text. Throws if the name is unknown (listing the known names)
// or the text does not parse. Does not validate ranges: call the config's validate() afterwards.
template <class Config>
void set_config_field(const std::vector<ConfigField<Config>>& fields, Config& config,
                      std::string_view name, std::string_view text) {
  for (const ConfigField<Config>& field : fields) {
    if (field.name == name) {
      field.set(config, text);
      return;
    }
  }
  std::string known;
  for (const ConfigField<Config>& field : fields) known += (known.empty() ? "" : ", ") + field.name;
  throw_field_error(name, "unknown field (expected one of: " + known + ")");
}

// Helpers to declare table rows from data members.
template <class Config>
ConfigField<Config> real_field(std::string name, std::string unit, std::string description,
                               double Config::*member) {
  std::string key = name;
  return {std::move(name), std::move(unit), std::move(description),
          [key, member](Config& c, std::string_view text) { c.*member = parse_real_field(key, text); },
          [member](const Config& c) { return format_real(c.*member); }};
}

template <class Config>
ConfigField<Config> bool_field(std::string name, std::string description, bool Config::*member) {
  std::string key = name;
  return {std::move(name), "", std::move(description),
          [key, member](Config& c, std::string_view text) { c.*member = parse_bool_field(key, text); },
          [member](const Config& c) { return format_bool(c.*member); }};
}

}  // namespace cartpole
