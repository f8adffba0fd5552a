// The catalogue of damaged run directories: each entry of tests/data/run_directories/ is a run
// directory (or a file given as one) with one defect, named after it. The command that reads the
// damaged part must exit 1 with a message naming the file (and line, column or key) and what was
// wrong, write nothing, and leave the run directory as it was; never a crash, never exit 0 or 2.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "tests/support/cartpole_command.h"
#include "tests/support/temp_files.h"

namespace cartpole {
namespace {

namespace fs = std::filesystem;

const std::string kCatalogue = "tests/data/run_directories/";

struct DamagedRunDirectory {
  std::string entry;    // under tests/data/run_directories/
  std::string command;  // plot, render, check or report
  std::vector<std::string> message_parts;
};
void PrintTo(const DamagedRunDirectory& c, std::ostream* os) { *os << c.command << " " << c.entry; }

// `path` with `suffix` appended: a file beside the scratch directory (appended piecewise: GCC 12's
// -Wrestrict misfires on string + literal here).
std::string beside(const fs::path& path, const char* suffix) {
  std::string text = path.string();
  text.append(suffix);
  return text;
}

class DamagedRunDirectoryTest : public ::testing::TestWithParam<DamagedRunDirectory> {};

TEST_P(DamagedRunDirectoryTest, ExitsWithAClearMessage) {
  const DamagedRunDirectory& c = GetParam();
  if ((c.command == "render" && !CARTPOLE_WITH_RENDER) || ((c.command == "plot" || c.command == "report") && !CARTPOLE_WITH_PLOTS)) {
    GTEST_SKIP() << "this build has no " << c.command;
  }
  const std::string directory = kCatalogue + c.entry;
  const fs::path out = fs::path(::testing::TempDir()) / ("damaged_run_" + c.command + "_" + c.entry);
  fs::remove_all(out);
  fs::remove(beside(out, ".mp4"));
  fs::remove(beside(out, ".xml"));
  std::string arguments = c.command + " " + directory;
  if (c.command == "plot") arguments += " --out " + (out / "plots").string();
  if (c.command == "render") arguments += " --out " + beside(out, ".mp4");
  if (c.command == "check") arguments += " --golden tests/golden/lqr_balance.json --junit " + beside(out, ".xml");
  if (c.command == "report") {
    fs::create_directories(out);  // the page's directory: report does not make it
    arguments += " --out " + (out / "report.html").string();
  }
  const std::vector<std::string> before = testing::directory_listing(directory);

  const testing::CommandResult r = testing::run_cartpole(arguments);
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("error: " + directory), std::string::npos) << r.output;
  for (const std::string& part : c.message_parts) {
    EXPECT_NE(r.output.find(part), std::string::npos) << "missing '" << part << "' in: " << r.output;
  }
  EXPECT_EQ(r.output.find("terminate called"), std::string::npos) << r.output;
  EXPECT_EQ(testing::directory_listing(directory), before) << "the command changed " << directory;
  // The report still makes its page (it notes the damage); every other command writes nothing.
  if (c.command != "report") {
    EXPECT_FALSE(fs::exists(out)) << out << " was written";
    EXPECT_FALSE(fs::exists(beside(out, ".mp4"))) << out << ".mp4 was written";
    EXPECT_FALSE(fs::exists(beside(out, ".xml"))) << out << ".xml was written";
  }
}

const std::vector<DamagedRunDirectory>& damaged_run_directories() {
  static const std::vector<DamagedRunDirectory> catalogue = {
      {"a_file_not_a_directory.txt", "plot", {": not a directory (expected a run directory"}},
      {"a_file_not_a_directory.txt", "check", {": not a directory (expected a run directory"}},
      {"not_a_run_directory", "render", {": not a run directory (no scenario.yaml; expected the output of cartpole run --out)"}},
      {"not_a_run_directory", "check", {"not_a_run_directory/metrics.json: cannot open the metrics of a run: no such file"}},
      {"telemetry_missing", "plot", {": not a run directory (no telemetry.csv"}},
      {"scenario_missing", "render", {": not a run directory (no scenario.yaml"}},
      {"metrics_missing", "check", {"metrics_missing/metrics.json: cannot open"}},
      {"metrics_missing", "report", {"metrics_missing/metrics.json: cannot open"}},
      {"metrics_not_json", "check", {"metrics_not_json/metrics.json: not valid JSON", "line 2, column 1"}},
      {"metrics_not_an_object", "report", {"metrics.json: expected a JSON object (the metrics of a run), got array"}},
      {"metrics_without_status", "check", {"metrics.json: no \"status\" (every run's metrics.json has one"}},
      {"metrics_unknown_status", "check",
       {"metrics.json: status: expected one of completed, fell, diverged, track_limit, interrupted, error, got \"done\""}},
      {"metrics_value_not_a_number", "check", {"metrics.json: metrics.theta_peak_abs: expected a number or null, got \"big\""}},
      {"metrics_nested_too_deep", "check", {"metrics_nested_too_deep/metrics.json: nested more than 64 levels deep"}},
      {"metrics_nested_too_deep", "report", {"metrics_nested_too_deep/metrics.json: nested more than 64 levels deep"}},
      {"metrics_section_not_an_object", "check", {"metrics.json: metrics: expected an object, got array"}},
      {"run_json_not_json", "plot", {"run_json_not_json/run.json: not valid JSON", "line 1, column 1"}},
      {"run_json_not_json", "report", {"run_json_not_json: damaged run directory (the page notes it)", "run.json: not valid JSON"}},
      {"model_copy_missing", "plot", {"model_copy_missing/model/cartpole.urdf: missing from the run directory", "records it with SHA-256"}},
      {"model_copy_changed", "render", {"model/cartpole.urdf: SHA-256 differs from the one recorded in", "run.json"}},
      {"model_copy_changed", "report", {"damaged run directory (the page notes it)", "SHA-256 differs"}},
      {"scenario_unknown_key", "plot", {"scenario_unknown_key/scenario.yaml:21: sead: unknown key (did you mean 'seed'?)"}},
      {"scenario_video_width_odd", "render",
       {"scenario_video_width_odd/scenario.yaml:84: outputs.video.width: H.264 yuv420p needs even sizes, got 641x480"}},
      {"scenario_lists_a_disturbance_the_telemetry_lacks", "plot",
       {": scenario.yaml lists 1 disturbances but telemetry.csv has 0 disturbance columns"}},
      {"telemetry_empty", "plot", {"telemetry_empty/telemetry.csv:1: empty telemetry file, expected a header row"}},
      {"telemetry_header_only", "render", {"telemetry_header_only/telemetry.csv: telemetry file has a header but no rows"}},
      {"telemetry_row_too_short", "plot", {"telemetry_row_too_short/telemetry.csv:6: expected 23 columns, got 10"}},
      {"telemetry_cell_not_a_number", "render", {"telemetry.csv:4: column 'x [m]': expected a number, got 'abc'"}},
      {"telemetry_column_renamed", "plot", {"telemetry.csv:1: column 3: expected 'x_dot [m/s]', got 'x_velocity'"}},
      {"telemetry_time_going_back", "plot",
       {"telemetry.csv:5: column 't [s]': expected a finite time after the previous row's 0.002 s, got '0.001'"}},
      {"telemetry_time_not_a_finite_number", "report", {"telemetry.csv:5: column 't [s]': expected a finite time", "got 'nan'"}},
      {"telemetry_is_a_directory", "plot", {"telemetry_is_a_directory/telemetry.csv: not a regular file (expected the run's telemetry.csv)"}},
      {"telemetry_binary_garbage", "render", {"telemetry.csv:1: not a cartpole telemetry header"}},
      {"telemetry_unexpected_column", "plot", {"telemetry.csv:1: column 24: unexpected column 'foo'"}},
      {"golden_check_not_json", "report", {"damaged run directory (the page notes it)", "golden_check.json: not valid JSON"}}};
  return catalogue;
}

INSTANTIATE_TEST_SUITE_P(Catalogue, DamagedRunDirectoryTest, ::testing::ValuesIn(damaged_run_directories()),
                         [](const ::testing::TestParamInfo<DamagedRunDirectory>& param) {
                           std::string name = param.param.command + "_" + param.param.entry;
                           std::replace(name.begin(), name.end(), '.', '_');
                           return name;
                         });

// Every entry of the catalogue's directory has its case, so a damaged run directory cannot be
// added without the test of its message.
TEST(DamagedRunDirectoryCatalogue, EveryEntryHasItsTest) {
  for (const auto& entry : fs::directory_iterator(kCatalogue)) {
    const std::string name = entry.path().filename().string();
    const bool listed = std::any_of(damaged_run_directories().begin(), damaged_run_directories().end(),
                                    [&](const DamagedRunDirectory& c) { return c.entry == name; });
    EXPECT_TRUE(listed) << kCatalogue << name << " has no entry in the catalogue";
  }
  for (const DamagedRunDirectory& c : damaged_run_directories()) {
    EXPECT_TRUE(fs::exists(kCatalogue + c.entry)) << c.entry;
  }
}

}  // namespace
}  // namespace cartpole
