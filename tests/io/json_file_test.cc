#include "src/io/json_file.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "cartpole/core/error.h"
#include "tests/support/temp_files.h"

namespace cartpole {
namespace {

using ::testing::HasSubstr;

// Found by tests/fuzz/golden_reader_fuzz in the golden reader, and the same here, the reader of a
// run directory's metrics.json and run.json: a number beyond a double's range is valid JSON that
// nlohmann rejects with out_of_range, which escaped uncaught (`cartpole check` aborted, exit 134).
TEST(JsonFile, NumberBeyondDoubleRangeIsAnError) {
  const std::string path = (testing::fresh_directory("json_file_overflow") / "metrics.json").string();
  testing::write_file(path, R"({"status": "completed", "t_end": 1e400})");
  try {
    read_json_file(path, "a metrics file");
    FAIL() << "expected cartpole::Error";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr(path + ": a number does not fit a double (|x| < 1.8e308)"));
    EXPECT_THAT(e.what(), HasSubstr("number overflow parsing '1e400'"));
  }
}

TEST(JsonFile, MalformedJsonIsAnError) {
  const std::string path = (testing::fresh_directory("json_file_malformed") / "run.json").string();
  testing::write_file(path, "{");
  EXPECT_THROW(read_json_file(path, "a run file"), Error);
}

}  // namespace
}  // namespace cartpole
