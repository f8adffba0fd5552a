// run.json's "video" record: added to the provenance without disturbing its other keys, replaced
// by a later video, the path relative to the run directory when inside it; a damaged run.json is
// an error naming it, and a run directory without one is left alone.
#include "src/io/run_video_record.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "cartpole/core/error.h"
#include "tests/support/temp_files.h"

namespace cartpole {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

TEST(RunVideoRecordTest, AddsTheVideoAndKeepsTheRestInOrder) {
  const fs::path dir = testing::fresh_directory("run_video_record_adds");
  testing::write_file(dir / "run.json", "{\"project\": \"cartpole\", \"scenario\": \"lab\", \"seed\": 7}\n");
  record_video_in_run_json(dir.string(), {(dir / "video.mp4").string(), 600, 2, "llvmpipe (LLVM 15.0.6, 256 bits)"});
  const nlohmann::ordered_json run = nlohmann::ordered_json::parse(testing::read_file(dir / "run.json"));
  EXPECT_EQ(run.dump(), "{\"project\":\"cartpole\",\"scenario\":\"lab\",\"seed\":7,\"video\":{\"file\":\"video.mp4\","
                        "\"frames\":600,\"render_threads\":2,\"gl_renderer\":\"llvmpipe (LLVM 15.0.6, 256 bits)\"}}");

  // A later video replaces the record; one outside the run directory is named absolutely.
  const fs::path elsewhere = testing::fresh_directory("run_video_record_elsewhere") / "v.mp4";
  record_video_in_run_json(dir.string(), {elsewhere.string(), 30, 1, "softpipe"});
  const nlohmann::ordered_json again = nlohmann::ordered_json::parse(testing::read_file(dir / "run.json"));
  EXPECT_EQ(again.at("video").at("file"), fs::absolute(elsewhere).lexically_normal().generic_string());
  EXPECT_EQ(again.at("video").at("gl_renderer"), "softpipe");
  EXPECT_EQ(again.at("video").at("render_threads"), 1);
  EXPECT_EQ(again.size(), 4u);
}

TEST(RunVideoRecordTest, ADamagedRunJsonIsAnErrorNamingIt) {
  const fs::path dir = testing::fresh_directory("run_video_record_damaged");
  testing::write_file(dir / "run.json", "[1, 2]");
  try {
    record_video_in_run_json(dir.string(), {(dir / "video.mp4").string(), 1, 1, "llvmpipe"});
    ADD_FAILURE() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), (dir / "run.json").string() + ": expected a JSON object (a run's provenance), got array");
  }
  testing::write_file(dir / "run.json", "{\"project\": ");
  try {
    record_video_in_run_json(dir.string(), {(dir / "video.mp4").string(), 1, 1, "llvmpipe"});
    ADD_FAILURE() << "expected an error";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr((dir / "run.json").string() + ": not valid JSON"));
  }
  EXPECT_EQ(testing::read_file(dir / "run.json"), "{\"project\": ");  // left as it was
}

TEST(RunVideoRecordTest, ARunDirectoryWithoutRunJsonIsLeftAlone) {
  const fs::path dir = testing::fresh_directory("run_video_record_none");
  record_video_in_run_json(dir.string(), {(dir / "video.mp4").string(), 1, 1, "llvmpipe"});
  EXPECT_TRUE(fs::is_empty(dir));
}

}  // namespace
}  // namespace cartpole
