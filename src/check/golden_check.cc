#include "src/check/golden_check.h"

#include "src/io/json_file.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "cartpole/core/error.h"
#include "src/core/number_format.h"
#include "cartpole/core/tape.h"
#include "cartpole/core/name_lists.h"

namespace cartpole {
namespace {

using Json = nlohmann::ordered_json;

// Parses "windows[0].theta_peak_abs" into {"windows", 0, "theta_peak_abs"}.
struct PathPart {
  std::string name;       // empty for an index
  std::optional<size_t> index;
};

std::vector<PathPart> parse_key(const std::string& key) {
  std::vector<PathPart> parts;
  size_t i = 0;
  auto bad = [&key](const std::string& what) {
    return Error("metric key '" + key + "': " + what + " (expected e.g. theta_rms, windows[0].theta_peak_abs)");
  };
  while (i < key.size()) {
    if (key[i] == '[') {
      const size_t close = key.find(']', i);
      if (close == std::string::npos) throw bad("unclosed '['");
      const std::string digits = key.substr(i + 1, close - i - 1);
      if (digits.empty() || !std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; })) {
        throw bad("index '" + digits + "' is not a non-negative integer");
      }
      parts.push_back({"", static_cast<size_t>(std::stoul(digits))});
      i = close + 1;
      if (i < key.size() && key[i] == '.') ++i;
    } else {
      size_t end = key.find_first_of(".[", i);
      if (end == std::string::npos) end = key.size();
      if (end == i) throw bad("empty name");
      parts.push_back({key.substr(i, end - i), std::nullopt});
      i = end;
      if (i < key.size() && key[i] == '.') {
        ++i;
        if (i == key.size()) throw bad("trailing '.'");
      }
    }
  }
  if (parts.empty()) throw bad("empty key");
  return parts;
}

const Json* follow(const Json& root, const std::vector<PathPart>& parts) {
  const Json* node = &root;
  for (const PathPart& part : parts) {
    if (part.index) {
      if (!node->is_array() || *part.index >= node->size()) return nullptr;
      node = &(*node)[*part.index];
    } else {
      if (!node->is_object() || !node->contains(part.name)) return nullptr;
      node = &node->at(part.name);
    }
  }
  return node;
}

std::string value_text(const Json& value) {
  if (value.is_number()) return format_double(value.get<double>());
  if (value.is_string()) return value.get<std::string>();
  return value.dump();
}

CheckRow exact_row(const std::string& name, const std::optional<std::string>& actual, const std::string& expected) {
  CheckRow row;
  row.name = name;
  row.actual = actual.value_or("missing");
  row.expected = expected;
  row.tolerance = "exact";
  row.pass = actual && *actual == expected;
  if (!actual) row.message = name + " missing from the run";
  else if (!row.pass) row.message = name + " is '" + *actual + "', golden expects '" + expected + "'";
  return row;
}

CheckRow metric_row(const GoldenMetric& metric, const Json& document) {
  CheckRow row;
  row.name = metric.key;
  row.expected = metric.expected ? format_double(*metric.expected) : "null";
  row.tolerance = metric.tolerance_text();
  const Json* actual = find_metric(document, metric.key);
  if (actual == nullptr) {
    row.actual = "missing";
    row.message = "metric '" + metric.key + "' is not in metrics.json";
    return row;
  }
  row.actual = value_text(*actual);
  if (!metric.expected) {
    row.pass = actual->is_null();
    if (!row.pass) row.message = "expected null, the run has " + row.actual;
    return row;
  }
  if (!actual->is_number()) {
    row.message = "expected a number, the run has " + row.actual;
    return row;
  }
  const double value = actual->get<double>();
  const double error = std::abs(value - *metric.expected);
  const double allowed = metric.allowed_deviation();
  row.deviation = allowed > 0.0 ? error / allowed : (error == 0.0 ? 0.0 : INFINITY);
  row.pass = std::isfinite(value) && error <= allowed;
  if (!row.pass) {
    std::ostringstream message;
    message.precision(4);  // a readable deviation; the table's actual/expected columns stay exact
    message << "off by " << value - *metric.expected;
    if (*metric.expected != 0.0) message << " (" << 100.0 * (value - *metric.expected) / std::abs(*metric.expected) << " %)";
    message << ", allowed " << allowed;
    row.message = message.str();
  }
  return row;
}

}  // namespace

int CheckReport::failures() const {
  return static_cast<int>(std::count_if(rows.begin(), rows.end(), [](const CheckRow& r) { return !r.pass; }));
}

const Json* find_metric(const Json& metrics_document, const std::string& key) {
  const std::vector<PathPart> parts = parse_key(key);
  if (metrics_document.contains("metrics")) {
    if (const Json* found = follow(metrics_document.at("metrics"), parts)) return found;
  }
  return follow(metrics_document, parts);
}

CheckReport check_against_golden(const Golden& golden, const Json& metrics_document,
                                 const std::optional<std::string>& scenario_name) {
  CheckReport report;
  report.golden_file = golden.file;
  report.rows.push_back(exact_row("scenario", scenario_name, golden.scenario));
  std::optional<std::string> status;
  if (metrics_document.contains("status") && metrics_document.at("status").is_string()) {
    status = metrics_document.at("status").get<std::string>();
  }
  CheckRow status_row = exact_row("status", status, golden.status);
  if (!status_row.pass && metrics_document.contains("message")) {
    status_row.message += ": " + value_text(metrics_document.at("message"));
  }
  report.rows.push_back(status_row);
  for (const GoldenMetric& metric : golden.metrics) report.rows.push_back(metric_row(metric, metrics_document));
  return report;
}


std::optional<std::string> run_scenario_name(const std::string& run_directory) {
  const std::filesystem::path run_file = std::filesystem::path(run_directory) / "run.json";
  if (!std::filesystem::exists(run_file)) return std::nullopt;
  const Json run = read_json_file(run_file.string());
  if (!run.contains("scenario") || !run.at("scenario").is_string()) return std::nullopt;
  return run.at("scenario").get<std::string>();
}

namespace {

// A damaged metrics.json is bad input (exit 1), not a failed check (exit 2): the shape every run
// writes, a known status and a number or null per metric.
void require_run_metrics_shape(const Json& document, const std::string& file) {
  auto kind = [](const Json& value) { return value.is_null() ? std::string("null") : std::string(value.type_name()); };
  if (!document.is_object()) {
    throw Error(file + ": expected a JSON object (the metrics of a run), got " + kind(document));
  }
  if (!document.contains("status")) {
    throw Error(file + ": no \"status\" (every run's metrics.json has one; is this the output of cartpole run?)");
  }
  const Json& status = document.at("status");
  const std::vector<std::string>& known = run_status_names();
  const bool found = status.is_string() && std::find(known.begin(), known.end(), status.get<std::string>()) != known.end();
  if (!found) throw Error(file + ": status: expected one of " + join(known) + ", got " + status.dump());
  if (!document.contains("metrics")) return;
  const Json& metrics = document.at("metrics");
  if (!metrics.is_object()) throw Error(file + ": metrics: expected an object, got " + kind(metrics));
  for (const auto& [key, value] : metrics.items()) {
    if (key == "windows") {
      if (!value.is_array()) throw Error(file + ": metrics.windows: expected an array, got " + kind(value));
    } else if (!value.is_number() && !value.is_null()) {
      throw Error(file + ": metrics." + key + ": expected a number or null, got " + value.dump());
    }
  }
}

}  // namespace

Json read_run_metrics(const std::string& run_directory) {
  if (!std::filesystem::is_directory(run_directory)) {
    throw Error(run_directory + (std::filesystem::exists(run_directory)
                                     ? ": not a directory (expected a run directory, the output of cartpole run --out)"
                                     : ": no such run directory"));
  }
  const std::string file = (std::filesystem::path(run_directory) / "metrics.json").string();
  Json metrics = read_json_file(file, "the metrics of a run");
  require_run_metrics_shape(metrics, file);
  return metrics;
}

CheckReport check_run_directory(const Golden& golden, const std::string& run_directory) {
  const Json metrics = read_run_metrics(run_directory);
  CheckReport report = check_against_golden(golden, metrics, run_scenario_name(run_directory));
  report.run_directory = run_directory;
  return report;
}

namespace {

// Width in terminal columns of UTF-8 text ("±" is two bytes, one column).
size_t display_width(const std::string& text) {
  return static_cast<size_t>(std::count_if(text.begin(), text.end(), [](char c) {
    return (static_cast<unsigned char>(c) & 0xC0) != 0x80;
  }));
}

}  // namespace

std::string format_check_table(const CheckReport& report) {
  size_t name_width = 6, actual_width = 6, expected_width = 8, tolerance_width = 9;
  for (const CheckRow& row : report.rows) {
    name_width = std::max(name_width, display_width(row.name));
    actual_width = std::max(actual_width, display_width(row.actual));
    expected_width = std::max(expected_width, display_width(row.expected));
    tolerance_width = std::max(tolerance_width, display_width(row.tolerance));
  }
  std::string out;
  auto pad = [](const std::string& text, size_t width) {
    const size_t used = display_width(text);
    return text + std::string(width > used ? width - used : 0, ' ');
  };
  out += "check " + report.run_directory + " against " + report.golden_file + "\n";
  out += pad("metric", name_width) + "  " + pad("actual", actual_width) + "  " + pad("expected", expected_width) +
         "  " + pad("tolerance", tolerance_width) + "  result\n";
  for (const CheckRow& row : report.rows) {
    out += pad(row.name, name_width) + "  " + pad(row.actual, actual_width) + "  " + pad(row.expected, expected_width) +
           "  " + pad(row.tolerance, tolerance_width) + "  " + (row.pass ? "PASS" : "FAIL");
    if (!row.pass) out += "  " + row.message;
    out += "\n";
  }
  const int failures = report.failures();
  out += failures == 0 ? "PASSED: all " + std::to_string(report.rows.size()) + " checks\n"
                       : "FAILED: " + std::to_string(failures) + " of " + std::to_string(report.rows.size()) +
                             " checks\n";
  return out;
}

}  // namespace cartpole
