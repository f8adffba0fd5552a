#include "src/identify/csv_log.h"

#include <algorithm>
#include <array>
#include <numbers>
#include <cstdlib>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>

#include "cartpole/core/name_lists.h"
#include "cartpole/core/error.h"
#include "src/core/input_file.h"

namespace cartpole::identify {
namespace {

struct Unit {
  const char* name;
  double to_si;
};
struct Role {
  const char* name;
  bool required;
  std::vector<Unit> units;
};

const std::vector<Role>& roles() {
  static const std::vector<Role> table = {
      {"t", true, {{"s", 1.0}, {"ms", 1e-3}}},
      {"force", true, {{"N", 1.0}}},
      {"x", true, {{"m", 1.0}, {"mm", 1e-3}}},
      {"theta", true, {{"rad", 1.0}, {"deg", std::numbers::pi / 180.0}}},
      {"x_dot", false, {{"m/s", 1.0}, {"mm/s", 1e-3}}},
      {"theta_dot", false, {{"rad/s", 1.0}, {"deg/s", std::numbers::pi / 180.0}}},
  };
  return table;
}

std::vector<std::string> role_names() {
  std::vector<std::string> names;
  for (const Role& r : roles()) names.emplace_back(r.name);
  return names;
}

std::string trim(const std::string& s) {
  const size_t begin = s.find_first_not_of(" \t\r");
  if (begin == std::string::npos) return "";
  return s.substr(begin, s.find_last_not_of(" \t\r") - begin + 1);
}

std::vector<std::string> split(const std::string& line, char separator) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, separator)) cells.push_back(trim(cell));
  if (!line.empty() && line.back() == separator) cells.emplace_back();
  return cells;
}

// "# map: t=time_ms, x=enc_x" -> column name by role.
std::map<std::string, std::string> read_mapping(const std::string& text, const std::string& where) {
  std::map<std::string, std::string> column_of_role;
  for (const std::string& entry : split(text, ',')) {
    const size_t eq = entry.find('=');
    if (eq == std::string::npos) throw Error(where + "map entry '" + entry + "': expected ROLE=COLUMN");
    const std::string role = trim(entry.substr(0, eq)), column = trim(entry.substr(eq + 1));
    const std::vector<std::string> names = role_names();
    if (std::find(names.begin(), names.end(), role) == names.end()) {
      throw Error(where + "map entry '" + entry + "': unknown role '" + role + "'" + did_you_mean(role, names) +
                  "; the roles are " + join(names));
    }
    if (column.empty()) throw Error(where + "map entry '" + entry + "': no column name after '='");
    column_of_role[role] = column;
  }
  return column_of_role;
}

}  // namespace

ExperimentLog read_csv_log(const std::string& path) {
  require_regular_file(path, "log file");
  std::ifstream in(path);
  if (!in) throw Error(path + ": cannot open log file");
  ExperimentLog log;
  log.source = log.file = path;
  std::string line;
  size_t line_number = 0;
  std::map<std::string, std::string> column_of_role;
  bool mapped = false;
  std::string header_line;
  while (std::getline(in, line)) {
    ++line_number;
    const std::string text = trim(line);
    if (text.empty()) continue;
    if (text[0] == '#') {
      const std::string comment = trim(text.substr(1));
      if (comment.rfind("map:", 0) == 0) {
        column_of_role = read_mapping(comment.substr(4), path + ":" + std::to_string(line_number) + ": ");
        mapped = true;
      }
      continue;
    }
    header_line = text;
    break;
  }
  if (header_line.empty()) throw Error(path + ": no header row (expected e.g. 't [s],force [N],x [m],theta [rad]')");
  const std::string header_where = path + ":" + std::to_string(line_number) + ": ";
  // Column index of each role, with its unit's factor.
  std::map<std::string, std::pair<size_t, double>> column;
  const std::vector<std::string> cells = split(header_line, ',');
  for (size_t c = 0; c < cells.size(); ++c) {
    const std::string& cell = cells[c];
    const size_t open = cell.rfind('['), close = cell.rfind(']');
    if (open == std::string::npos || close != cell.size() - 1 || close < open) {
      throw Error(header_where + "column " + std::to_string(c + 1) + " '" + cell +
                  "': expected 'NAME [UNIT]', e.g. 'theta [rad]'");
    }
    const std::string name = trim(cell.substr(0, open)), unit = trim(cell.substr(open + 1, close - open - 1));
    std::string role = name;
    if (mapped) {
      role.clear();
      for (const auto& [r, col] : column_of_role) {
        if (col == name) role = r;
      }
    }
    const Role* found = nullptr;
    for (const Role& r : roles()) {
      if (role == r.name) found = &r;
    }
    if (!found) {
      throw Error(header_where + "column " + std::to_string(c + 1) + ": unknown column '" + name + "'" +
                  (mapped ? " (not in the '# map:' line)" : did_you_mean(name, role_names()) + "; the columns are " +
                                                                join(role_names()) + " (or name yours with '# map: ROLE=COLUMN, ...')"));
    }
    if (column.count(role)) throw Error(header_where + "column " + std::to_string(c + 1) + ": a second '" + role + "' column");
    std::optional<double> factor;
    std::vector<std::string> unit_names;
    for (const Unit& u : found->units) {
      if (unit == u.name) factor = u.to_si;
      unit_names.emplace_back(u.name);
    }
    if (!factor) {
      throw Error(header_where + "column '" + name + "': unit '" + unit + "' is not one " + role + " takes (expected " +
                  join(unit_names, " or ") + ")");
    }
    column[role] = {c, *factor};
  }
  for (const Role& r : roles()) {
    if (r.required && !column.count(r.name)) {
      throw Error(header_where + "no '" + r.name + "' column" +
                  (mapped && column_of_role.count(r.name) ? " (the map names '" + column_of_role[r.name] + "', not in the header)" : ""));
    }
  }
  const auto value_of = [&](const std::vector<double>& row, const std::string& role) {
    const auto& [index, factor] = column.at(role);
    return row[index] * factor;
  };
  std::vector<double> row(cells.size());
  while (std::getline(in, line)) {
    ++line_number;
    const std::string text = trim(line);
    if (text.empty() || text[0] == '#') continue;
    const std::vector<std::string> values = split(text, ',');
    const std::string where = path + ":" + std::to_string(line_number) + ": ";
    if (values.size() != cells.size()) {
      throw Error(where + "expected " + std::to_string(cells.size()) + " cells, got " + std::to_string(values.size()));
    }
    for (size_t c = 0; c < values.size(); ++c) {
      char* end = nullptr;
      row[c] = std::strtod(values[c].c_str(), &end);
      if (values[c].empty() || *end != '\0') {
        throw Error(where + "column '" + cells[c] + "': expected a number, got '" + values[c] + "'");
      }
    }
    log.t.push_back(value_of(row, "t"));
    log.force.push_back(value_of(row, "force"));
    log.x.push_back(value_of(row, "x"));
    log.theta.push_back(value_of(row, "theta"));
    if (column.count("x_dot")) log.x_dot.push_back(value_of(row, "x_dot"));
    if (column.count("theta_dot")) log.theta_dot.push_back(value_of(row, "theta_dot"));
    log.line.push_back(line_number);
  }
  return log;
}

}  // namespace cartpole::identify
