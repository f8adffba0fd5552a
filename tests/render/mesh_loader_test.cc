// Each mesh format of tests/data/meshes/ loads with the expected triangles, extent, units and
// outward faces; the URDF scale applies (mirroring too); unreadable or surfaceless files are
// errors naming the file; the cache reads a file once.
#include "render/mesh_loader.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "cartpole/core/error.h"

namespace cartpole {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

void expect_bounds(const MeshData& mesh, const Eigen::Vector3d& min, const Eigen::Vector3d& max) {
  constexpr double tolerance = 1e-6;  // float vertices
  EXPECT_LT((mesh.bounds.min() - min).norm(), tolerance) << mesh.bounds.min().transpose();
  EXPECT_LT((mesh.bounds.max() - max).norm(), tolerance) << mesh.bounds.max().transpose();
}

Eigen::Vector3d normal(const MeshData& mesh, size_t vertex) {
  const float* n = &mesh.vertices[6 * vertex + 3];
  return Eigen::Vector3f(n[0], n[1], n[2]).cast<double>();
}

// For a convex mesh around `centre`: every triangle's winding (counter-clockwise seen from
// outside) and its vertices' unit normals point away from the centre.
void expect_faces_outward(const MeshData& mesh, const Eigen::Vector3d& centre) {
  for (size_t t = 0; t < mesh.triangle_count(); ++t) {
    const Eigen::Vector3d a = mesh.position(3 * t), b = mesh.position(3 * t + 1), c = mesh.position(3 * t + 2);
    const Eigen::Vector3d winding = (b - a).cross(c - a);
    const Eigen::Vector3d outward = (a + b + c) / 3.0 - centre;
    EXPECT_GT(winding.dot(outward), 0.0) << "triangle " << t;
    for (size_t k = 0; k < 3; ++k) {
      EXPECT_NEAR(normal(mesh, 3 * t + k).norm(), 1.0, 1e-5);
      EXPECT_GT(normal(mesh, 3 * t + k).dot(winding), 0.0) << "triangle " << t << " vertex " << k;
    }
  }
}

std::string load_error(const std::string& file) {
  try {
    load_mesh_file(file, Eigen::Vector3d::Ones());
    ADD_FAILURE() << file << " loaded";
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(MeshLoader, AsciiStlLoadsItsFacets) {
  const MeshData mesh = load_mesh_file("tests/data/meshes/box.stl", Eigen::Vector3d::Ones());
  EXPECT_EQ(mesh.triangle_count(), 12u);
  expect_bounds(mesh, {-0.15, -0.1, -0.05}, {0.15, 0.1, 0.05});
  expect_faces_outward(mesh, Eigen::Vector3d::Zero());
}

TEST(MeshLoader, ObjQuadsAreTriangulatedAndGetFlatNormals) {
  const MeshData mesh = load_mesh_file("tests/data/meshes/box.obj", Eigen::Vector3d::Ones());
  EXPECT_EQ(mesh.triangle_count(), 12u);
  expect_bounds(mesh, {-0.5, -1.0, -1.5}, {0.5, 1.0, 1.5});
  expect_faces_outward(mesh, Eigen::Vector3d::Zero());
  // The file has no normals: generated per face, not smoothed across the box's 90 degree edges.
  for (size_t i = 0; i < 3 * mesh.triangle_count(); ++i) {
    EXPECT_NEAR(normal(mesh, i).cwiseAbs().maxCoeff(), 1.0, 1e-5) << normal(mesh, i).transpose();
  }
}

TEST(MeshLoader, ColladaUnitAndNodeTransformApplyButNotItsUpAxis) {
  // Centimetres, Z_UP, node translated 10 cm along z (see the file's comment).
  const MeshData mesh = load_mesh_file("tests/data/meshes/tetrahedron_cm_z_up.dae", Eigen::Vector3d::Ones());
  EXPECT_EQ(mesh.triangle_count(), 4u);
  expect_bounds(mesh, {0.0, 0.0, 0.1}, {0.1, 0.2, 0.4});
  expect_faces_outward(mesh, Eigen::Vector3d(0.025, 0.05, 0.175));  // the centroid
}

TEST(MeshLoader, TheUrdfScaleAppliesPerAxis) {
  const MeshData mesh = load_mesh_file("tests/data/meshes/box.stl", Eigen::Vector3d(2.0, 1.0, 0.5));
  expect_bounds(mesh, {-0.3, -0.1, -0.025}, {0.3, 0.1, 0.025});
  expect_faces_outward(mesh, Eigen::Vector3d::Zero());
}

TEST(MeshLoader, AMirroringScaleKeepsFacesFacingOut) {
  const MeshData mesh = load_mesh_file("tests/data/meshes/tetrahedron_cm_z_up.dae", Eigen::Vector3d(-1.0, 1.0, 1.0));
  expect_bounds(mesh, {-0.1, 0.0, 0.1}, {0.0, 0.2, 0.4});
  expect_faces_outward(mesh, Eigen::Vector3d(-0.025, 0.05, 0.175));
}

TEST(MeshLoader, AFileAssimpCannotReadNamesItAndAssimpsReason) {
  EXPECT_THAT(load_error("tests/data/meshes/truncated.stl"),
              AllOf(HasSubstr("tests/data/meshes/truncated.stl"), HasSubstr("cannot read the mesh"),
                    HasSubstr("assimp: ")));
  EXPECT_THAT(load_error("tests/data/meshes/absent.stl"),
              AllOf(HasSubstr("tests/data/meshes/absent.stl"), HasSubstr("assimp: ")));
}

TEST(MeshLoader, AFileWithoutTrianglesIsAnError) {
  EXPECT_THAT(load_error("tests/data/meshes/lines_only.obj"),
              AllOf(HasSubstr("tests/data/meshes/lines_only.obj"), HasSubstr("no triangles")));
}

TEST(MeshLoader, TheCacheReadsEachFileAndScaleOnce) {
  MeshCache cache;
  const MeshData& first = cache.get("tests/data/meshes/box.stl", Eigen::Vector3d::Ones());
  const MeshData& again = cache.get("tests/data/meshes/../meshes/box.stl", Eigen::Vector3d::Ones());
  EXPECT_EQ(&first, &again);  // the same file under another spelling
  EXPECT_EQ(cache.size(), 1u);
  const MeshData& scaled = cache.get("tests/data/meshes/box.stl", Eigen::Vector3d(2.0, 1.0, 1.0));
  EXPECT_NE(&first, &scaled);
  EXPECT_EQ(cache.size(), 2u);
}

}  // namespace
}  // namespace cartpole
