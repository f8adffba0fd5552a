#include "cartpole/controllers/config_field.h"

#include <charconv>
#include <cmath>
#include <system_error>

#include "src/core/number_format.h"

namespace cartpole {
namespace {

std::string_view trim(std::string_view text) {
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first == std::string_view::npos) return {};
  const auto last = text.find_last_not_of(" \t\r\n");
  return text.substr(first, last - first + 1);
}

std::string quoted(std::string_view text) {
  std::string result = "'";
  result.append(text);
  result.push_back('\'');
  return result;
}

}  // namespace

void throw_field_error(std::string_view field, const std::string& what) {
  throw Error(SourceLocation{"", 0, 0, std::string(kControllerFieldPrefix) + std::string(field), ""}, what);
}

double parse_real_field(std::string_view field, std::string_view text) {
  const std::string_view t = trim(text);
  double value = 0.0;
  const auto [end, error] = std::from_chars(t.data(), t.data() + t.size(), value);
  if (t.empty() || error != std::errc() || end != t.data() + t.size()) {
    throw_field_error(field, "expected a real number, got " + quoted(text));
  }
  return value;
}

std::int64_t parse_integer_field(std::string_view field, std::string_view text) {
  const std::string_view t = trim(text);
  std::int64_t value = 0;
  const auto [end, error] = std::from_chars(t.data(), t.data() + t.size(), value);
  if (t.empty() || error != std::errc() || end != t.data() + t.size()) {
    throw_field_error(field, "expected an integer, got " + quoted(text));
  }
  return value;
}

bool parse_bool_field(std::string_view field, std::string_view text) {
  const std::string_view t = trim(text);
  if (t == "true") return true;
  if (t == "false") return false;
  throw_field_error(field, "expected true or false, got " + quoted(text));
}

std::vector<std::string> parse_name_list_field(std::string_view field, std::string_view text) {
  std::vector<std::string> names;
  std::string_view rest = text;
  while (true) {
    const auto comma = rest.find(',');
    const std::string_view item = trim(rest.substr(0, comma));
    if (item.empty()) {
      throw_field_error(field, "expected a comma-separated list of names, got " + quoted(text));
    }
    names.emplace_back(item);
    if (comma == std::string_view::npos) break;
    rest = rest.substr(comma + 1);
  }
  return names;
}

std::vector<std::vector<double>> parse_matrix_field(std::string_view field, std::string_view text) {
  std::vector<std::vector<double>> rows;
  std::string_view rest = text;
  while (true) {
    const auto semicolon = rest.find(';');
    std::string_view row_text = rest.substr(0, semicolon);
    std::vector<double> row;
    std::size_t pos = 0;
    while (true) {
      pos = row_text.find_first_not_of(" \t\r\n,", pos);
      if (pos == std::string_view::npos) break;
      const std::size_t end = row_text.find_first_of(" \t\r\n,", pos);
      row.push_back(parse_real_field(field, row_text.substr(pos, end - pos)));
      pos = end;
    }
    if (row.empty()) {
      throw_field_error(field, "expected rows of numbers separated by ';' (e.g. '-1, -1; 0, 0'), got " +
                                   quoted(text));
    }
    rows.push_back(std::move(row));
    if (semicolon == std::string_view::npos) break;
    rest = rest.substr(semicolon + 1);
  }
  return rows;
}

std::string format_real(double value) { return format_double(value); }

std::string format_bool(bool value) { return value ? "true" : "false"; }

std::string format_name_list(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& name : names) text += (text.empty() ? "" : ", ") + name;
  return text;
}

std::string format_matrix(const std::vector<std::vector<double>>& rows) {
  std::string text;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (i > 0) text += "; ";
    for (std::size_t j = 0; j < rows[i].size(); ++j) {
      if (j > 0) text += ", ";
      text += format_real(rows[i][j]);
    }
  }
  return text;
}

void require_finite(std::string_view field, double value, std::string_view unit) {
  if (!std::isfinite(value)) {
    throw_field_error(field, "must be a finite number [" + std::string(unit) + "] (got " +
                                 format_real(value) + ")");
  }
}

void require_positive(std::string_view field, double value, std::string_view unit) {
  if (!(std::isfinite(value) && value > 0.0)) {
    throw_field_error(field, "must be finite and > 0 [" + std::string(unit) + "] (got " +
                                 format_real(value) + ")");
  }
}

void require_non_negative(std::string_view field, double value, std::string_view unit) {
  if (!(std::isfinite(value) && value >= 0.0)) {
    throw_field_error(field, "must be finite and >= 0 [" + std::string(unit) + "] (got " +
                                 format_real(value) + ")");
  }
}

}  // namespace cartpole
