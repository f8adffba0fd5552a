#include "src/io/run_report.h"

#include <algorithm>
#include <fstream>
#include <string>

#include "cartpole/core/name_lists.h"
#include "cartpole/metrics/metric_registry.h"

#include "src/io/build_info.h"

namespace cartpole {
namespace {

nlohmann::ordered_json optional_number(const std::optional<double>& value) {
  return value ? nlohmann::ordered_json(*value) : nlohmann::ordered_json(nullptr);
}

std::string cpu_model() {
  std::ifstream cpuinfo("/proc/cpuinfo");
  std::string line;
  while (std::getline(cpuinfo, line)) {
    if (line.rfind("model name", 0) == 0) {
      const size_t colon = line.find(':');
      if (colon != std::string::npos) return line.substr(line.find_first_not_of(' ', colon + 1));
    }
  }
  return "unknown";
}

}  // namespace

nlohmann::ordered_json metrics_json(const RunResult& result, const BalanceMetrics& m) {
  nlohmann::ordered_json j;
  j["status"] = to_string(result.status);
  j["t_end"] = result.t_end;
  if (!result.message.empty()) j["message"] = result.message;
  nlohmann::ordered_json& metrics = j["metrics"];
  for (const auto& [name, value] : m.values) metrics[name] = optional_number(value);
  nlohmann::ordered_json windows = nlohmann::ordered_json::array();
  for (const WindowMetrics& w : m.windows) {
    windows.push_back({{"disturbance", w.disturbance},
                       {"start", w.start},
                       {"end", w.end},
                       {"theta_peak_abs", w.theta_peak_abs},
                       {"recovery_time", optional_number(w.recovery_time)}});
  }
  metrics["windows"] = windows;
  nlohmann::ordered_json controller = nlohmann::ordered_json::object();
  for (const auto& [name, value] : m.controller_final) controller[name] = value;
  j["controller"] = controller;
  return j;
}

std::string why_not_a_metrics_key(const std::string& key) {
  const std::vector<std::string> names = metric_registry().names();
  if (key == "t_end" || std::find(names.begin(), names.end(), key) != names.end()) return "";
  if (key.rfind("controller.", 0) == 0 && key.size() > 11) return "";
  const std::string listing = "; a run reports t_end, " + join(names) + ", windows[i]." +
                              join(window_metric_fields(), "|windows[i].") + " and controller.<channel>";
  if (key.rfind("windows[", 0) == 0) {
    const size_t close = key.find(']');
    const std::string digits = close == std::string::npos ? "" : key.substr(8, close - 8);
    if (digits.empty() || digits.size() > 9 || digits.find_first_not_of("0123456789") != std::string::npos) {
      return "expected windows[<index>].<field>" + listing;
    }
    const std::string field = key.compare(close + 1, 1, ".") == 0 ? key.substr(close + 2) : "";
    const std::vector<std::string>& fields = window_metric_fields();
    if (std::find(fields.begin(), fields.end(), field) != fields.end()) return "";
    return "no window metric '" + field + "'" + did_you_mean(field, fields) + listing;
  }
  return "no run reports such a metric" + did_you_mean(key, names) + listing;
}

nlohmann::ordered_json provenance_json(const Provenance& p) {
  nlohmann::ordered_json j;
  j["project"] = "cartpole";
  j["version"] = kProjectVersion;
  j["git_revision"] = kGitRevision;
  for (const auto& [key, value] : p.engine) j[key] = value;
  j["compiler"] = kCompiler;
  j["build_type"] = kBuildType;
  j["cpu"] = cpu_model();
  j["scenario"] = p.scenario_name;
  j["scenario_file"] = p.scenario_file;
  j["plant"] = p.plant;
  j["seed"] = p.seed;
  j["sim_time"] = p.sim_time;
  j["wall_time"] = p.wall_time;
  j["real_time_factor"] = p.wall_time > 0.0 ? p.sim_time / p.wall_time : 0.0;
  return j;
}

std::string json_text(const nlohmann::ordered_json& document) {
  // Inputs are checked for UTF-8 where they are read, but paths may be any bytes on Linux (a
  // scenario or --out named in Latin-1): such a byte is written as U+FFFD, never a failure
  // half-way through a run directory.
  return document.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n";
}

}  // namespace cartpole
