#include "src/io/run_model_files.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "cartpole/core/error.h"
#include "src/io/file_digest.h"
#include "src/io/run_report.h"
#include "tests/support/temp_files.h"

namespace cartpole {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

fs::path fresh_directory(const std::string& name) { return testing::fresh_directory("run_model_files_" + name); }
void write(const fs::path& path, const std::string& bytes) { testing::write_file(path, bytes); }
std::string read(const fs::path& path) { return testing::read_file(path); }

std::string verify_error(const fs::path& run_directory) {
  try {
    verify_run_model_files(run_directory.string());
  } catch (const Error& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected verify_run_model_files to throw for " << run_directory;
  return "";
}

// A run directory carrying a model and one mesh, recorded in run.json, as write_run_outputs makes it.
struct CarriedRun {
  fs::path dir;
  RunModelFiles files;
};

CarriedRun carried_run(const std::string& name) {
  const fs::path source = fresh_directory(name + "_source");
  write(source / "robot.urdf", "<robot name=\"r\"/>\n");
  write(source / "meshes" / "cart.stl", "solid cart\nendsolid cart\n");
  CarriedRun run{fresh_directory(name), {}};
  run.files.model = copy_into_run_directory((source / "robot.urdf").string(), run.dir.string(), "model/robot.urdf");
  run.files.meshes.push_back(
      copy_into_run_directory((source / "meshes" / "cart.stl").string(), run.dir.string(), "model/meshes/cart.stl"));
  nlohmann::ordered_json run_json = {{"project", "cartpole"}};
  record_run_model_files(run.files, run_json);
  write(run.dir / "run.json", json_text(run_json));
  return run;
}

TEST(CopyIntoRunDirectory, CopiesTheBytesAndDigestsThem) {
  const CarriedRun run = carried_run("copy");
  EXPECT_EQ(read(run.dir / "model" / "robot.urdf"), "<robot name=\"r\"/>\n");
  EXPECT_EQ(read(run.dir / "model" / "meshes" / "cart.stl"), "solid cart\nendsolid cart\n");
  EXPECT_EQ(run.files.model.file, "model/robot.urdf");
  EXPECT_EQ(run.files.model.sha256, sha256_hex("<robot name=\"r\"/>\n"));
  EXPECT_EQ(run.files.meshes.at(0).file, "model/meshes/cart.stl");
  EXPECT_EQ(run.files.meshes.at(0).sha256, sha256_hex_of_file((run.dir / "model" / "meshes" / "cart.stl").string()));
}

TEST(CopyIntoRunDirectory, MissingSourceIsAnErrorNamingIt) {
  const fs::path dir = fresh_directory("missing_source");
  const std::string source = (dir / "gone.urdf").string();
  try {
    copy_into_run_directory(source, dir.string(), "model/gone.urdf");
    FAIL() << "expected an Error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), source + ": cannot read file: No such file or directory");
  }
}

TEST(RecordRunModelFiles, WritesModelMeshesAndWhatWasNotCopied) {
  RunModelFiles files;
  files.model = {"model/robot.urdf", std::string(64, 'a')};
  files.meshes.push_back({"model/meshes/cart.stl", std::string(64, 'b')});
  nlohmann::ordered_json run_json;
  record_run_model_files(files, run_json);
  EXPECT_EQ(run_json.dump(), "{\"model\":{\"file\":\"model/robot.urdf\",\"sha256\":\"" + std::string(64, 'a') +
                                 "\"},\"meshes\":[{\"file\":\"model/meshes/cart.stl\",\"sha256\":\"" +
                                 std::string(64, 'b') + "\"}]}");
  files.meshes_not_copied.push_back({"package://robot/pole.stl", "a URI"});
  record_run_model_files(files, run_json);
  EXPECT_EQ(run_json.at("meshes_not_copied").dump(),
            "[{\"reference\":\"package://robot/pole.stl\",\"reason\":\"a URI\"}]");
}

TEST(VerifyRunModelFiles, IntactCopiesPass) {
  const CarriedRun run = carried_run("intact");
  EXPECT_NO_THROW(verify_run_model_files(run.dir.string()));
}

TEST(VerifyRunModelFiles, ChangedModelNamesTheFileAndBothDigests) {
  const CarriedRun run = carried_run("changed_model");
  const fs::path copy = run.dir / "model" / "robot.urdf";
  write(copy, "<robot name=\"s\"/>\n");  // one byte changed
  EXPECT_EQ(verify_error(run.dir), copy.string() + ": SHA-256 differs from the one recorded in " +
                                       (run.dir / "run.json").string() + " (recorded " + run.files.model.sha256 +
                                       ", actual " + sha256_hex("<robot name=\"s\"/>\n") +
                                       "): the file was changed after the run");
}

TEST(VerifyRunModelFiles, ChangedMeshIsCaughtToo) {
  const CarriedRun run = carried_run("changed_mesh");
  write(run.dir / "model" / "meshes" / "cart.stl", "solid other\nendsolid other\n");
  const std::string message = verify_error(run.dir);
  EXPECT_THAT(message, HasSubstr((run.dir / "model" / "meshes" / "cart.stl").string() + ": SHA-256 differs"));
  EXPECT_THAT(message, HasSubstr("recorded " + run.files.meshes.at(0).sha256));
}

TEST(VerifyRunModelFiles, MissingCopyIsNamed) {
  const CarriedRun run = carried_run("missing_copy");
  fs::remove(run.dir / "model" / "robot.urdf");
  EXPECT_EQ(verify_error(run.dir), (run.dir / "model" / "robot.urdf").string() +
                                       ": missing from the run directory (" + (run.dir / "run.json").string() +
                                       " records it with SHA-256 " + run.files.model.sha256 + ")");
}

TEST(VerifyRunModelFiles, RunDirectoriesThatRecordNoModelPassUnchecked) {
  EXPECT_NO_THROW(verify_run_model_files(fresh_directory("no_run_json").string()));
  const fs::path older = fresh_directory("older_run_json");
  write(older / "run.json", "{\"project\": \"cartpole\", \"scenario\": \"lab\"}\n");
  EXPECT_NO_THROW(verify_run_model_files(older.string()));
}

TEST(VerifyRunModelFiles, RecordedPathsMustStayInsideTheRunDirectory) {
  const fs::path dir = fresh_directory("escaping");
  const std::string sha(64, '0');
  write(dir / "run.json", "{\"model\": {\"file\": \"../elsewhere/robot.urdf\", \"sha256\": \"" + sha + "\"}}");
  EXPECT_EQ(verify_error(dir), (dir / "run.json").string() +
                                   ": model.file: expected a path inside the run directory (got "
                                   "'../elsewhere/robot.urdf')");
  write(dir / "run.json", "{\"model\": {\"file\": \"/etc/robot.urdf\", \"sha256\": \"" + sha + "\"}}");
  EXPECT_THAT(verify_error(dir), HasSubstr("model.file: expected a path inside the run directory"));
}

TEST(VerifyRunModelFiles, MalformedEntriesAreErrorsNamingTheKey) {
  const fs::path dir = fresh_directory("malformed");
  write(dir / "run.json", "{\"model\": {\"file\": \"model/robot.urdf\"}}");
  EXPECT_EQ(verify_error(dir), (dir / "run.json").string() + ": model.sha256: expected a string (got nothing)");
  write(dir / "run.json", "{\"model\": {\"file\": \"model/robot.urdf\", \"sha256\": 7}}");
  EXPECT_EQ(verify_error(dir), (dir / "run.json").string() + ": model.sha256: expected a string (got 7)");
  write(dir / "run.json", "{\"model\": ");
  EXPECT_THAT(verify_error(dir), HasSubstr((dir / "run.json").string() + ": not valid JSON"));
}

}  // namespace
}  // namespace cartpole
