#include "src/check/golden.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "cartpole/core/error.h"
#include "src/core/input_file.h"
#include "src/core/number_format.h"
#include "cartpole/core/name_lists.h"
#include "cartpole/core/tape.h"
#include "src/io/json_file.h"
#include "src/io/run_report.h"

namespace cartpole {
namespace {

using Json = nlohmann::ordered_json;

std::string type_name(const Json& value) { return value.is_null() ? "null" : std::string(value.type_name()); }

std::string read_text(const std::string& path) { return read_input_file(path, "golden file"); }

std::string required_string(const Json& document, const std::string& key, const std::string& file) {
  if (!document.contains(key)) throw Error(file + ": key '" + key + "': missing (expected a string)");
  const Json& value = document.at(key);
  if (!value.is_string() || value.get<std::string>().empty()) {
    throw Error(file + ": key '" + key + "': expected a non-empty string, got " + type_name(value) + " " +
                value.dump());
  }
  return value.get<std::string>();
}

std::optional<double> tolerance(const Json& entry, const std::string& name, const std::string& where) {
  if (!entry.contains(name)) return std::nullopt;
  const Json& value = entry.at(name);
  if (!value.is_number() || !std::isfinite(value.get<double>()) || value.get<double>() < 0.0) {
    throw Error(where + "." + name + "': expected a finite number >= 0, got " + type_name(value) + " " +
                value.dump());
  }
  return value.get<double>();
}

GoldenMetric parse_metric(const std::string& key, const Json& entry, const std::string& file) {
  const std::string where = file + ": key 'metrics." + key;
  if (!entry.is_object()) {
    throw Error(where + "': expected an object {expected, abs_tol|rel_tol, why}, got " + type_name(entry));
  }
  static const std::vector<std::string> known = {"expected", "abs_tol", "rel_tol", "why", "reference"};
  for (const auto& [field, value] : entry.items()) {
    if (std::find(known.begin(), known.end(), field) == known.end()) {
      throw Error(where + "." + field + "': unknown field (expected one of expected, abs_tol, rel_tol, why, reference)");
    }
  }
  // A key no run reports is a mistake in the golden (exit 1), not a metric the run lost (a check
  // that fails, exit 2).
  if (const std::string why = why_not_a_metrics_key(key); !why.empty()) throw Error(where + "': " + why);
  GoldenMetric metric;
  metric.key = key;
  if (!entry.contains("expected")) throw Error(where + ".expected': missing (expected a number or null)");
  const Json& expected = entry.at("expected");
  if (expected.is_number()) {
    metric.expected = expected.get<double>();
    if (!std::isfinite(*metric.expected)) throw Error(where + ".expected': expected a finite number");
  } else if (!expected.is_null()) {
    throw Error(where + ".expected': expected a number or null, got " + type_name(expected) + " " + expected.dump());
  }
  metric.abs_tol = tolerance(entry, "abs_tol", where);
  metric.rel_tol = tolerance(entry, "rel_tol", where);
  // Beyond 100 % a relative tolerance admits a value of the other sign, or any value: no check.
  if (metric.rel_tol && *metric.rel_tol > 1.0) {
    throw Error(where + ".rel_tol': " + format_double(*metric.rel_tol) +
                " is more than 100 % (then any value of either sign passes); a bound that wide is an abs_tol");
  }
  if (metric.expected && !metric.abs_tol && !metric.rel_tol) {
    throw Error(where + "': a numeric expectation needs abs_tol and/or rel_tol (found neither)");
  }
  if (!metric.expected && (metric.abs_tol || metric.rel_tol)) {
    throw Error(where + "': a null expectation takes no tolerance");
  }
  if (!entry.contains("why") || !entry.at("why").is_string() || entry.at("why").get<std::string>().empty()) {
    throw Error(where + ".why': missing or empty (every tolerance needs its justification)");
  }
  metric.why = entry.at("why").get<std::string>();
  if (entry.contains("reference")) {
    if (!entry.at("reference").is_boolean()) {
      throw Error(where + ".reference': expected true or false, got " + type_name(entry.at("reference")) + " " +
                  entry.at("reference").dump());
    }
    metric.reference = entry.at("reference").get<bool>();
  }
  return metric;
}

std::string percent(double fraction) {
  std::ostringstream out;
  out << fraction * 100.0 << " %";
  return out.str();
}

}  // namespace

double GoldenMetric::allowed_deviation() const {
  if (!expected) return 0.0;
  double allowed = 0.0;
  if (abs_tol) allowed = std::max(allowed, *abs_tol);
  if (rel_tol) allowed = std::max(allowed, *rel_tol * std::abs(*expected));
  return allowed;
}

std::string GoldenMetric::tolerance_text() const {
  if (!expected) return "null";
  if (abs_tol && rel_tol) return "±max(" + format_double(*abs_tol) + ", " + percent(*rel_tol) + ")";
  if (rel_tol) return "±" + percent(*rel_tol);
  return "±" + format_double(*abs_tol);
}

Golden parse_golden(const std::string& text, const std::string& file) {
  Golden golden;
  golden.file = file;
  golden.document = parse_json_text(text, file);
  const Json& document = golden.document;
  if (!document.is_object()) throw Error(file + ": expected a JSON object at the top, got " + type_name(document));
  static const std::vector<std::string> known = {"scenario", "status", "source", "metrics"};
  for (const auto& [key, value] : document.items()) {
    if (std::find(known.begin(), known.end(), key) == known.end()) {
      throw Error(file + ": key '" + key + "': unknown (expected scenario, status, source, metrics)");
    }
  }
  golden.scenario = required_string(document, "scenario", file);
  golden.status = required_string(document, "status", file);
  const std::vector<std::string>& statuses = run_status_names();
  if (std::find(statuses.begin(), statuses.end(), golden.status) == statuses.end()) {
    throw Error(file + ": key 'status': unknown run status '" + golden.status + "'" +
                did_you_mean(golden.status, statuses) + "; statuses: " + join(statuses));
  }
  if (document.contains("source")) golden.source = required_string(document, "source", file);
  if (!document.contains("metrics")) throw Error(file + ": key 'metrics': missing (expected an object)");
  const Json& metrics = document.at("metrics");
  if (!metrics.is_object() || metrics.empty()) {
    throw Error(file + ": key 'metrics': expected a non-empty object, got " + type_name(metrics) + " " +
                metrics.dump().substr(0, 40));
  }
  for (const auto& [key, entry] : metrics.items()) golden.metrics.push_back(parse_metric(key, entry, file));
  return golden;
}

Golden load_golden(const std::string& path) { return parse_golden(read_text(path), path); }

}  // namespace cartpole
