// The catalogue of bad logs (tests/data/identify/bad_logs/): each fixture gets its own message,
// naming the file and, where there is one, the line. Its completeness test lists the directory.
#include "src/identify/experiment_log.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <set>

#include "cartpole/core/error.h"

namespace cartpole::identify {
namespace {

struct BadLog {
  std::string file;
  std::string message;  // expected in the error, after "<path>"
};
void PrintTo(const BadLog& c, std::ostream* os) { *os << c.file; }

const std::string kDir = "tests/data/identify/bad_logs/";

const std::vector<BadLog>& bad_logs() {
  static const std::vector<BadLog> catalogue = {
      {"non_monotonic_time.csv", ":24: time 0.2 s does not increase (the sample before is at 0.21 s)"},
      {"gap.csv", ":33: a gap: 0.04 s after the sample before, the log's interval is 0.01 s (the fit needs uniform samples)"},
      {"nan_theta.csv", ":43: theta: expected a finite number, got nan"},
      {"too_short.csv", ": too short: 20 samples, the fit needs at least 50"},
      {"unknown_column.csv", ":2: column 5: unknown column 'temperature'; the columns are t, force, x, theta, x_dot, theta_dot"},
      {"pole_never_moves.csv", ": the pole never leaves theta = 0.1 rad (range 0 rad, less than 0.001): the log shows nothing"},
      {"bad_unit.csv", ":2: column 'x': unit 'inch' is not one x takes (expected m or mm)"},
      {"missing_theta.csv", ":2: no 'theta' column"},
      {"not_a_number.csv", ":13: column 'force [N]': expected a number, got 'zero'"},
      {"missing_cell.csv", ":15: expected 4 cells, got 3"},
      {"no_header.csv", ": no header row (expected e.g. 't [s],force [N],x [m],theta [rad]')"},
      {"no_unit.csv", ":2: column 1 't': expected 'NAME [UNIT]', e.g. 'theta [rad]'"},
      {"unknown_map_role.csv", ":2: map entry 'time=t': unknown role 'time'"},
  };
  return catalogue;
}

class BadLogTest : public ::testing::TestWithParam<BadLog> {};

TEST_P(BadLogTest, IsRefusedNamingFileAndLine) {
  const BadLog& c = GetParam();
  try {
    read_experiment_log(kDir + c.file);
    FAIL() << c.file << " was accepted";
  } catch (const Error& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.rfind(kDir + c.file, 0), 0u) << message;
    EXPECT_NE(message.find(c.message), std::string::npos) << "expected '" << c.message << "' in: " << message;
  }
}

INSTANTIATE_TEST_SUITE_P(Catalogue, BadLogTest, ::testing::ValuesIn(bad_logs()),
                         [](const ::testing::TestParamInfo<BadLog>& case_info) {
                           return case_info.param.file.substr(0, case_info.param.file.find('.'));
                         });

TEST(BadLogCatalogue, EveryFixtureHasACase) {
  std::set<std::string> cases;
  for (const BadLog& c : bad_logs()) cases.insert(c.file);
  for (const auto& entry : std::filesystem::directory_iterator(kDir)) {
    EXPECT_TRUE(cases.count(entry.path().filename().string())) << entry.path() << " has no case in the catalogue";
  }
  EXPECT_EQ(cases.size(), bad_logs().size());
}

TEST(ExperimentLog, ARunDirectoryThatIsNotOneIsRefused) {
  const auto dir = std::filesystem::path(::testing::TempDir()) / "not_a_run";
  std::filesystem::create_directories(dir);
  try {
    read_experiment_log(dir.string());
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("not a run directory"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace cartpole::identify
