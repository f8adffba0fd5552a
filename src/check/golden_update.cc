#include "src/check/golden_update.h"

#include <cmath>
#include <filesystem>
#include <sstream>

#include "src/check/golden_check.h"
#include "cartpole/core/error.h"
#include "src/core/number_format.h"
#include "src/io/atomic_file.h"
#include "src/io/json_file.h"
#include "src/io/run_report.h"

namespace cartpole {
namespace {

using Json = nlohmann::ordered_json;

std::string text_of(const Json& value) {
  return value.is_number() ? format_double(value.get<double>()) : value.is_string() ? value.get<std::string>() : value.dump();
}

}  // namespace

GoldenUpdate update_golden(const Golden& golden, const Json& metrics_document,
                           const std::optional<std::string>& scenario_name) {
  GoldenUpdate update;
  Json document = golden.document;
  auto note = [&update](const std::string& name, const Json& old_value, const Json& new_value) {
    std::string line = name + ": " + text_of(old_value) + " -> " + text_of(new_value);
    const bool changed = old_value != new_value;
    if (changed && old_value.is_number() && new_value.is_number() && old_value.get<double>() != 0.0) {
      std::ostringstream relative;
      relative.setf(std::ios::showpos);
      relative << " (" << 100.0 * (new_value.get<double>() - old_value.get<double>()) / std::abs(old_value.get<double>())
               << " %)";
      line += relative.str();
    }
    line += changed ? "" : " (unchanged)";
    update.changed += changed ? 1 : 0;
    update.diff.push_back(line);
  };
  if (scenario_name && *scenario_name != golden.scenario) {
    throw Error(golden.file + ": key 'scenario': the golden is for '" + golden.scenario + "' but the run is '" +
                *scenario_name + "'; refusing to overwrite it with another scenario's values");
  }
  if (!metrics_document.contains("status") || !metrics_document.at("status").is_string()) {
    throw Error(golden.file + ": cannot update: the run's metrics.json has no status");
  }
  note("status", document["status"], metrics_document.at("status"));
  document["status"] = metrics_document.at("status");
  for (const GoldenMetric& metric : golden.metrics) {
    const Json* actual = find_metric(metrics_document, metric.key);
    if (actual == nullptr) {
      throw Error(golden.file + ": key 'metrics." + metric.key + "': the run has no such metric; remove the entry or fix the key");
    }
    Json& expected = document["metrics"][metric.key]["expected"];
    if (metric.reference) {
      update.diff.push_back(metric.key + ": " + text_of(expected) + " kept (reference value; the run has " +
                            text_of(*actual) + ")");
      continue;
    }
    if (expected.is_null() != actual->is_null() || (!actual->is_null() && !actual->is_number())) {
      throw Error(golden.file + ": key 'metrics." + metric.key + "': the value changes from " + text_of(expected) +
                  " to " + text_of(*actual) + "; edit this entry (and its tolerance) by hand");
    }
    note(metric.key, expected, *actual);
    expected = *actual;
  }
  update.text = json_text(document);
  return update;
}

GoldenUpdate update_golden_file(const std::string& golden_path, const std::string& run_directory) {
  const Golden golden = load_golden(golden_path);
  const std::filesystem::path dir(run_directory);
  const Json metrics = read_json_file((dir / "metrics.json").string());
  GoldenUpdate update = update_golden(golden, metrics, run_scenario_name(run_directory));
  write_file_atomically(golden_path, update.text);
  return update;
}

}  // namespace cartpole
