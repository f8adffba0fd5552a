#include "src/check/check_record.h"

#include <filesystem>

#include "src/io/atomic_file.h"
#include "src/io/json_file.h"
#include "src/io/run_report.h"

namespace cartpole {

nlohmann::ordered_json check_report_json(const CheckReport& report) {
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  for (const CheckRow& row : report.rows) {
    nlohmann::ordered_json r = {{"name", row.name},         {"actual", row.actual}, {"expected", row.expected},
                                {"tolerance", row.tolerance}, {"deviation", nullptr}, {"pass", row.pass},
                                {"message", row.message}};
    if (row.deviation) r["deviation"] = *row.deviation;
    rows.push_back(r);
  }
  return {{"golden", report.golden_file}, {"passed", report.passed()}, {"failures", report.failures()}, {"rows", rows}};
}

void record_check_in_run_directory(const CheckReport& report) {
  write_file_atomically((std::filesystem::path(report.run_directory) / kGoldenCheckFile).string(),
                        json_text(check_report_json(report)));
}

std::optional<nlohmann::ordered_json> recorded_check(const std::string& run_directory) {
  const std::filesystem::path path = std::filesystem::path(run_directory) / kGoldenCheckFile;
  if (!std::filesystem::exists(path)) return std::nullopt;
  return read_json_file(path.string(), "the golden check of a run directory");
}

}  // namespace cartpole
