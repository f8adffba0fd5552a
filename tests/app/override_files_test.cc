// `--set key=@FILE` (src/app/override_files.h): the file's value replaces the reference, so what
// the library applies (and records) is the value itself.
#include "src/app/override_files.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include "cartpole/core/error.h"

namespace cartpole {
namespace {

using ::testing::HasSubstr;

std::string write_file(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "/" + name;
  std::ofstream(path) << text;
  return path;
}

TEST(OverrideFiles, TheKeysOwnBlockOfAnIdentifiedFileBecomesTheValue) {
  const std::string path = write_file("identified.yaml",
                                      "# fitted\nmodel_overrides:\n  links:\n    cart: {mass: 0.6990076020078937}\n");
  const std::vector<std::string> out = expand_override_files({"duration=2", "model_overrides=@" + path});
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0], "duration=2");
  EXPECT_EQ(out[1], "model_overrides={links: {cart: {mass: 0.6990076020078937}}}");  // the digits as written
}

TEST(OverrideFiles, AnyOtherMappingIsTheValueWhole) {
  const std::string path = write_file("sensors.yaml", "theta: {noise_std: 0.001}\nx: {noise_std: 0.0001}\n");
  EXPECT_EQ(expand_override_files({"sensors=@" + path})[0], "sensors={theta: {noise_std: 0.001}, x: {noise_std: 0.0001}}");
}

TEST(OverrideFiles, AListComesFromTheOneKeyNamedLikeTheAssignment) {
  const std::string path = write_file("pushes.yaml", "disturbances:\n  - {kind: cart_force, force: 2, always: true}\n");
  EXPECT_EQ(expand_override_files({"disturbances=@" + path})[0], "disturbances=[{kind: cart_force, force: 2, always: true}]");
}

TEST(OverrideFiles, AFileThatIsNotAMappingIsRefusedNamingTheAssignmentAndTheFile) {
  const std::string path = write_file("list.yaml", "- 1\n- 2\n");
  try {
    expand_override_files({"controller=@" + path});
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("--set controller=@" + path + ": " + path + ": expected a mapping"));
  }
}

}  // namespace
}  // namespace cartpole
