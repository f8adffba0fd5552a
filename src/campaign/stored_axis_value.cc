#include "src/campaign/stored_axis_value.h"

#include <sqlite3.h>
#include <yaml-cpp/yaml.h>

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <nlohmann/json.hpp>

#include "src/core/number_format.h"

namespace cartpole {
namespace {

// A decimal literal: sign, digits with an optional fraction (or a fraction alone), an optional
// exponent. Hexadecimal, `.inf`, `1_000` and the like are not numbers here.
bool is_decimal_literal(const std::string& s, bool& integer) {
  size_t i = 0;
  if (i < s.size() && (s[i] == '-' || s[i] == '+')) ++i;
  size_t digits = 0;
  while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) ++i, ++digits;
  integer = true;
  if (i < s.size() && s[i] == '.') {
    integer = false;
    ++i;
    while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) ++i, ++digits;
  }
  if (digits == 0) return false;
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    integer = false;
    ++i;
    if (i < s.size() && (s[i] == '-' || s[i] == '+')) ++i;
    size_t exponent_digits = 0;
    while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) ++i, ++exponent_digits;
    if (exponent_digits == 0) return false;
  }
  return i == s.size();
}

// A flow list or mapping as JSON: plain scalars that read as numbers, booleans or null become
// those; quoted and other scalars stay strings.
nlohmann::ordered_json json_of(const YAML::Node& node) {
  if (node.IsSequence()) {
    nlohmann::ordered_json list = nlohmann::ordered_json::array();
    for (const YAML::Node& item : node) list.push_back(json_of(item));
    return list;
  }
  if (node.IsMap()) {
    nlohmann::ordered_json map = nlohmann::ordered_json::object();
    for (const auto& entry : node) map[entry.first.Scalar()] = json_of(entry.second);
    return map;
  }
  if (node.IsNull()) return nullptr;
  const std::string& s = node.Scalar();
  if (node.Tag() == "!") return s;  // quoted in the YAML: a string whatever it looks like
  if (s == "true" || s == "True" || s == "TRUE") return true;
  if (s == "false" || s == "False" || s == "FALSE") return false;
  const StoredAxisValue scalar = stored_axis_value(s);
  if (scalar.type == StoredAxisValue::Type::integer) return scalar.integer;
  if (scalar.type == StoredAxisValue::Type::real) return scalar.real;
  return s;
}

}  // namespace

bool StoredAxisValue::operator==(const StoredAxisValue& o) const {
  if (type != o.type) return false;
  switch (type) {
    case Type::integer: return integer == o.integer;
    case Type::real: return real == o.real;
    case Type::text: return text == o.text;
  }
  return false;
}

std::string StoredAxisValue::description() const {
  switch (type) {
    case Type::integer: return std::to_string(integer) + " (INTEGER)";
    case Type::real: return format_double(real) + " (REAL)";
    case Type::text: return "'" + text.substr(0, 60) + (text.size() > 60 ? "...'" : "'") + " (TEXT)";
  }
  return "?";
}

StoredAxisValue stored_axis_value(const std::string& yaml_text) {
  StoredAxisValue value;
  bool integer = false;
  if (is_decimal_literal(yaml_text, integer)) {
    const char* begin = yaml_text.c_str() + (yaml_text[0] == '+' ? 1 : 0);
    const char* end = yaml_text.c_str() + yaml_text.size();
    if (integer) {
      long long n = 0;
      const auto [ptr, error] = std::from_chars(begin, end, n);
      if (error == std::errc() && ptr == end) {
        value.type = StoredAxisValue::Type::integer;
        value.integer = n;
        return value;
      }
    }
    const double x = std::strtod(yaml_text.c_str(), nullptr);  // a decimal literal: strtod reads it whole
    if (std::isfinite(x)) {
      value.type = StoredAxisValue::Type::real;
      value.real = x;
      return value;
    }
  }
  value.type = StoredAxisValue::Type::text;
  value.text = yaml_text;
  if (!yaml_text.empty() && (yaml_text.front() == '[' || yaml_text.front() == '{')) {
    try {
      value.text = json_of(YAML::Load(yaml_text)).dump();
    } catch (const YAML::Exception&) {
      // Not a flow collection after all: kept as written.
    }
  }
  return value;
}

void bind_axis_value(sqlite3_stmt* statement, int index, const StoredAxisValue& value) {
  switch (value.type) {
    case StoredAxisValue::Type::integer: sqlite3_bind_int64(statement, index, value.integer); break;
    case StoredAxisValue::Type::real: sqlite3_bind_double(statement, index, value.real); break;
    case StoredAxisValue::Type::text: sqlite3_bind_text(statement, index, value.text.c_str(), -1, SQLITE_TRANSIENT); break;
  }
}

StoredAxisValue read_axis_value(sqlite3_stmt* statement, int column, bool& ok) {
  StoredAxisValue value;
  ok = true;
  switch (sqlite3_column_type(statement, column)) {
    case SQLITE_INTEGER:
      value.type = StoredAxisValue::Type::integer;
      value.integer = sqlite3_column_int64(statement, column);
      break;
    case SQLITE_FLOAT:
      value.type = StoredAxisValue::Type::real;
      value.real = sqlite3_column_double(statement, column);
      break;
    case SQLITE_TEXT: {
      value.type = StoredAxisValue::Type::text;
      const unsigned char* text = sqlite3_column_text(statement, column);
      value.text = text ? reinterpret_cast<const char*>(text) : "";
      break;
    }
    default: ok = false;
  }
  return value;
}

}  // namespace cartpole
