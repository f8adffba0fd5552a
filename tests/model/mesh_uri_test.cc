// Every rule of resolve_mesh_uri on the fixtures in tests/data/meshes/ (a package layout under
// packages/), and every error naming the URDF, the reference, each path tried and what to do.
#include "src/model/mesh_uri.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "cartpole/core/error.h"

namespace cartpole {
namespace {

namespace fs = std::filesystem;
using ::testing::AllOf;
using ::testing::HasSubstr;

const std::string urdf = "tests/data/urdf/mesh_visuals.urdf";
const std::string packages = "tests/data/meshes/packages";
const fs::path box_stl = "tests/data/meshes/box.stl";
const fs::path pole_stl = "tests/data/meshes/packages/demo_description/meshes/pole.stl";

std::string resolution_error(const std::string& reference, const std::vector<std::string>& package_paths = {}) {
  try {
    const fs::path found = resolve_mesh_uri(reference, urdf, package_paths);
    ADD_FAILURE() << reference << " resolved to " << found;
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(MeshUri, RelativePathIsRelativeToTheUrdfDirectory) {
  const fs::path found = resolve_mesh_uri("../meshes/box.stl", urdf, {});
  EXPECT_EQ(found, box_stl);  // lexically normal
}

TEST(MeshUri, AbsolutePathIsUsedAsIs) {
  const fs::path absolute = fs::absolute(box_stl);
  EXPECT_EQ(resolve_mesh_uri(absolute.string(), urdf, {}), absolute);
}

TEST(MeshUri, FileUriNamesAnAbsoluteOrUrdfRelativePath) {
  const std::string absolute = fs::absolute(box_stl).string();
  EXPECT_EQ(resolve_mesh_uri("file://" + absolute, urdf, {}), absolute);
  EXPECT_EQ(resolve_mesh_uri("file://localhost" + absolute, urdf, {}), absolute);
  EXPECT_EQ(resolve_mesh_uri("file://../meshes/%62ox.stl", urdf, {}), box_stl);  // %62 is 'b'
}

TEST(MeshUri, PackageUriResolvesUnderAPackagesParentDirectory) {
  EXPECT_EQ(resolve_mesh_uri("package://demo_description/meshes/pole.stl", urdf, {packages}), pole_stl);
}

TEST(MeshUri, PackageUriResolvesUnderAPackageRootGivenDirectly) {
  // Named like the package, with or without a trailing slash.
  for (const std::string& root : {packages + "/demo_description", packages + "/demo_description/"}) {
    EXPECT_EQ(resolve_mesh_uri("package://demo_description/meshes/pole.stl", urdf, {root}), pole_stl) << root;
  }
}

TEST(MeshUri, TheFirstPackagePathHoldingTheFileWins) {
  const fs::path other = fs::path(::testing::TempDir()) / "mesh_uri_test_packages";
  fs::create_directories(other / "demo_description" / "meshes");
  std::ofstream(other / "demo_description" / "meshes" / "pole.stl") << "solid copy\nendsolid copy\n";
  const std::string reference = "package://demo_description/meshes/pole.stl";
  // A path without the package is passed over.
  EXPECT_EQ(resolve_mesh_uri(reference, urdf, {"tests/data/meshes", packages, other.string()}), pole_stl);
  EXPECT_EQ(resolve_mesh_uri(reference, urdf, {other.string(), packages}),
            (other / "demo_description" / "meshes" / "pole.stl").lexically_normal());
  fs::remove_all(other);
}

TEST(MeshUri, MissingRelativeFileNamesTheUrdfTheReferenceAndThePathTried) {
  EXPECT_THAT(resolution_error("../meshes/absent.stl"),
              AllOf(HasSubstr("mesh '../meshes/absent.stl'"), HasSubstr(urdf),
                    HasSubstr("tried tests/data/meshes/absent.stl"), HasSubstr("relative to the URDF's directory")));
  EXPECT_THAT(resolution_error("file:///nonexistent/absent.stl"),
              AllOf(HasSubstr("mesh 'file:///nonexistent/absent.stl'"), HasSubstr(urdf),
                    HasSubstr("tried /nonexistent/absent.stl")));
}

TEST(MeshUri, PackageWithoutPackagePathsSaysHowToGiveOne) {
  EXPECT_THAT(resolution_error("package://demo_description/meshes/pole.stl"),
              AllOf(HasSubstr("mesh 'package://demo_description/meshes/pole.stl'"), HasSubstr(urdf),
                    HasSubstr("package 'demo_description'"), HasSubstr("no package paths given"),
                    HasSubstr("the one holding demo_description/"), HasSubstr("--package-path"),
                    HasSubstr("package_paths")));
}

TEST(MeshUri, PackageNotFoundListsEveryCandidate) {
  const std::string message = resolution_error("package://demo_description/meshes/absent.stl",
                                               {"tests/data/meshes", packages + "/demo_description"});
  EXPECT_THAT(message, AllOf(HasSubstr("mesh 'package://demo_description/meshes/absent.stl'"), HasSubstr(urdf),
                             HasSubstr("package 'demo_description'"), HasSubstr("--package-path")));
  // Under each directory as a parent, and under the one named like the package as its root.
  EXPECT_THAT(message, HasSubstr("tried tests/data/meshes/demo_description/meshes/absent.stl, "
                                 "tests/data/meshes/packages/demo_description/demo_description/meshes/absent.stl, "
                                 "tests/data/meshes/packages/demo_description/meshes/absent.stl;"));
}

TEST(MeshUri, MalformedPackageUriSaysWhatIsExpected) {
  for (const std::string reference : {"package://demo_description", "package:///meshes/pole.stl"}) {
    EXPECT_THAT(resolution_error(reference, {packages}),
                AllOf(HasSubstr("mesh '" + reference + "'"), HasSubstr("expected package://NAME/path/to/mesh")));
  }
}

TEST(MeshUri, OtherSchemesAreRefusedNamingTheSchemeAndTheAlternatives) {
  for (const std::string scheme : {"http", "model"}) {
    const std::string reference = scheme + "://demo/pole.stl";
    EXPECT_THAT(resolution_error(reference, {packages}),
                AllOf(HasSubstr("mesh '" + reference + "'"), HasSubstr(urdf),
                      HasSubstr("unsupported URI scheme '" + scheme + "://'"), HasSubstr("package://NAME/PATH"),
                      HasSubstr("file://PATH")));
  }
}

TEST(MeshUri, EmptyReferenceIsAnError) {
  EXPECT_THAT(resolution_error(""), AllOf(HasSubstr(urdf), HasSubstr("empty filename")));
}

}  // namespace
}  // namespace cartpole
