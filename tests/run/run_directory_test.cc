// A run directory carries its model: the URDF and its meshes copied into RUN_DIR/model/, their
// SHA-256 in run.json, and a scenario.yaml naming the copy, so it re-runs bit for bit from anywhere.
#include "src/run/run_directory.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "src/io/file_digest.h"
#include "cartpole/run/scenario_run.h"
#include "tests/support/temp_files.h"
#include "src/scenario/scenario.h"

namespace cartpole {
namespace {

namespace fs = std::filesystem;
using ::testing::ElementsAre;
using ::testing::Field;
using ::testing::HasSubstr;

fs::path fresh_directory(const std::string& name) { return testing::fresh_directory("run_directory_" + name); }
void write(const fs::path& path, const std::string& bytes) { testing::write_file(path, bytes); }
std::string read(const fs::path& path) { return testing::read_file(path); }

Visual mesh_visual(const std::string& filename) {
  Visual visual;
  visual.geometry.type = Geometry::Type::mesh;
  visual.geometry.mesh_filename = filename;
  return visual;
}

TEST(CopyModelIntoRunDirectory, CopiesTheUrdfAndTheMeshesItsVisualsReferenceRelatively) {
  // robot/urdf/robot.urdf with robot/urdf/meshes/cart.stl and robot/common/pole.stl beside it.
  const fs::path source = fresh_directory("mesh_source");
  write(source / "robot" / "urdf" / "robot.urdf", "<robot name=\"r\"/>\n");
  write(source / "robot" / "urdf" / "meshes" / "cart.stl", "solid cart\nendsolid cart\n");
  write(source / "robot" / "common" / "pole.stl", "solid pole\nendsolid pole\n");
  ModelDescription model;
  model.source_path = (source / "robot" / "urdf" / "robot.urdf").string();
  Link cart;
  cart.name = "cart";
  cart.visuals = {mesh_visual("meshes/cart.stl"), mesh_visual("./meshes/cart.stl"), mesh_visual("meshes/cart.stl")};
  Link pole;
  pole.name = "pole";
  pole.visuals = {mesh_visual("../common/pole.stl"), mesh_visual("package://robot/meshes/tip.stl"),
                  mesh_visual("/opt/robot/tip.stl"), mesh_visual("meshes/missing.stl"),
                  mesh_visual("../../outside.stl"), mesh_visual("../beside.stl")};
  Visual box;  // primitives carry no file
  pole.visuals.push_back(box);
  model.links = {cart, pole};

  const fs::path run = fresh_directory("mesh_run");
  const RunModelFiles files = copy_model_into_run_directory(model, run.string());

  EXPECT_EQ(files.model.file, "model/robot.urdf");
  EXPECT_EQ(read(run / "model" / "robot.urdf"), "<robot name=\"r\"/>\n");
  EXPECT_EQ(files.model.sha256, sha256_hex("<robot name=\"r\"/>\n"));
  // Each at the same place relative to the copied URDF as to the original; one copy per file.
  EXPECT_THAT(files.meshes, ElementsAre(Field(&CopiedFile::file, "model/meshes/cart.stl"),
                                        Field(&CopiedFile::file, "common/pole.stl")));
  EXPECT_EQ(read(run / "model" / "meshes" / "cart.stl"), "solid cart\nendsolid cart\n");
  EXPECT_EQ(read(run / "common" / "pole.stl"), "solid pole\nendsolid pole\n");
  EXPECT_EQ(files.meshes.at(1).sha256, sha256_hex("solid pole\nendsolid pole\n"));

  ASSERT_EQ(files.meshes_not_copied.size(), 5u);
  const auto reason = [&](size_t i) { return files.meshes_not_copied.at(i).reference + " -> " + files.meshes_not_copied.at(i).reason; };
  EXPECT_EQ(reason(0), "package://robot/meshes/tip.stl -> link 'pole': a URI (package://): only paths relative to "
                       "the URDF are copied; the copied URDF still names the URI");
  EXPECT_EQ(reason(1), "/opt/robot/tip.stl -> link 'pole': an absolute path: only paths relative to the URDF are "
                       "copied; the copied URDF still names it");
  EXPECT_EQ(reason(2), "meshes/missing.stl -> link 'pole': not found at " +
                           (source / "robot" / "urdf" / "meshes" / "missing.stl").string());
  EXPECT_EQ(reason(3), "../../outside.stl -> link 'pole': its path relative to the URDF places the copy outside "
                       "the run directory");
  EXPECT_EQ(reason(4), "../beside.stl -> link 'pole': its path relative to the URDF places the copy beside the "
                       "run's own outputs");
}

// lqr_balance on a model copied to a temporary place, which is deleted after the run.
struct RunOnTemporaryModel {
  fs::path run_directory;
  std::string model_bytes;
};

RunOnTemporaryModel run_on_temporary_model(const std::string& name) {
  const fs::path model_directory = fresh_directory(name + "_model");
  fs::copy_file("models/cartpole.urdf", model_directory / "cartpole.urdf");
  RunOnTemporaryModel result{fresh_directory(name) / "run", read("models/cartpole.urdf")};
  write_run_outputs(run_scenario(load_scenario("scenarios/lqr_balance.yaml",
                                               {"model=" + (model_directory / "cartpole.urdf").string(), "duration=1"})),
                    result.run_directory.string());
  fs::remove_all(model_directory);
  return result;
}

TEST(WriteRunOutputs, CarriesTheModelAndRecordsItsDigest) {
  const RunOnTemporaryModel run = run_on_temporary_model("carries");
  EXPECT_EQ(read(run.run_directory / "model" / "cartpole.urdf"), run.model_bytes);
  const nlohmann::json run_json = nlohmann::json::parse(read(run.run_directory / "run.json"));
  EXPECT_EQ(run_json.at("model").at("file"), "model/cartpole.urdf");
  EXPECT_EQ(run_json.at("model").at("sha256"), sha256_hex_of_file((run.run_directory / "model/cartpole.urdf").string()));
  EXPECT_EQ(run_json.at("model").at("sha256"), sha256_hex(run.model_bytes));
  EXPECT_EQ(run_json.at("meshes"), nlohmann::json::array());  // the shipped models draw primitives only
  EXPECT_FALSE(run_json.contains("meshes_not_copied"));
  // scenario.yaml names the copy, relative to the run directory.
  EXPECT_THAT(read(run.run_directory / "scenario.yaml"), HasSubstr("\nmodel: model/cartpole.urdf\n"));
}

TEST(WriteRunOutputs, MovedRunDirectoryReRunsBitForBit) {
  const RunOnTemporaryModel run = run_on_temporary_model("moved");
  const fs::path moved = run.run_directory.parent_path() / "moved";
  fs::rename(run.run_directory, moved);

  const Scenario scenario = load_scenario((moved / "scenario.yaml").string());
  EXPECT_EQ(scenario.model_path, (moved / "model" / "cartpole.urdf").lexically_normal().string());
  const fs::path again = moved.parent_path() / "again";
  write_run_outputs(run_scenario(scenario), again.string());
  for (const char* file : {"telemetry.csv", "metrics.json", "scenario.yaml", "model/cartpole.urdf"}) {
    const std::string first = read(moved / file);
    EXPECT_FALSE(first.empty()) << file;
    EXPECT_TRUE(first == read(again / file)) << file << " differs in the re-run of the moved directory";
  }
}

TEST(WriteRunOutputs, ReRunIntoItsOwnDirectoryKeepsTheModel) {
  // cartpole run DIR/scenario.yaml --out DIR copies DIR/model/cartpole.urdf onto itself.
  const RunOnTemporaryModel run = run_on_temporary_model("own");
  const std::string telemetry = read(run.run_directory / "telemetry.csv");
  write_run_outputs(run_scenario(load_scenario((run.run_directory / "scenario.yaml").string())),
                    run.run_directory.string());
  EXPECT_EQ(read(run.run_directory / "model" / "cartpole.urdf"), run.model_bytes);
  EXPECT_TRUE(read(run.run_directory / "telemetry.csv") == telemetry);
}

}  // namespace
}  // namespace cartpole
