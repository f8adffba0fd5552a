#include "render/mesh_loader.h"

#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <system_error>

#include "cartpole/core/error.h"

namespace cartpole {
namespace {

// Node transforms (DAE scene graphs) and the COLLADA unit are baked into the vertices; normals
// are generated where the file has none, with hard edges above 60 degrees so boxes stay boxes.
constexpr unsigned kImportSteps = aiProcess_Triangulate | aiProcess_GenSmoothNormals | aiProcess_JoinIdenticalVertices |
                                  aiProcess_PreTransformVertices;
constexpr float kMaxSmoothingAngleDeg = 60.0f;

}  // namespace

MeshData load_mesh_file(const std::filesystem::path& file, const Eigen::Vector3d& scale) {
  Assimp::Importer importer;
  // COLLADA: assimp 5.2 puts two things in the root node's transform: the <unit meter> scale and,
  // unless told otherwise, a rotation of a Z_UP or X_UP file to Y_UP. URDF tools (RViz, Gazebo's
  // assimp loader, MoveIt) read a .dae as its coordinates times its unit, in the link's visual
  // frame: they skip that root transform and re-apply the unit themselves. Same result here: the
  // unit is kept, the up axis ignored (tests/render/mesh_loader_test.cc checks both).
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  importer.SetPropertyFloat(AI_CONFIG_PP_GSN_MAX_SMOOTHING_ANGLE, kMaxSmoothingAngleDeg);
  const aiScene* scene = importer.ReadFile(file.string(), kImportSteps);
  if (scene == nullptr) {
    throw Error(file.string() + ": cannot read the mesh (assimp: " + importer.GetErrorString() + ")");
  }

  // The URDF scale S maps positions p -> S p and normals n -> sign(det S) cofactor(S) n, which is
  // S's inverse transpose times |det S| (so still defined for a zero scale). A mirroring S
  // (negative determinant) also reverses the winding so faces keep facing out.
  const Eigen::Vector3f s = scale.cast<float>();
  const float determinant = s.x() * s.y() * s.z();
  const Eigen::Vector3f normal_factor =
      Eigen::Vector3f(s.y() * s.z(), s.x() * s.z(), s.x() * s.y()) * (determinant < 0.0f ? -1.0f : 1.0f);
  const bool mirrored = determinant < 0.0f;

  MeshData mesh;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh& part = *scene->mMeshes[m];
    for (unsigned f = 0; f < part.mNumFaces; ++f) {
      const aiFace& face = part.mFaces[f];
      if (face.mNumIndices != 3) continue;  // a point or a line: no surface to draw
      for (int corner = 0; corner < 3; ++corner) {
        const unsigned index = face.mIndices[mirrored ? 2 - corner : corner];
        const aiVector3D& p = part.mVertices[index];
        const Eigen::Vector3f position = Eigen::Vector3f(p.x, p.y, p.z).cwiseProduct(s);
        Eigen::Vector3f normal = Eigen::Vector3f::Zero();
        if (part.HasNormals()) {
          const aiVector3D& n = part.mNormals[index];
          normal = Eigen::Vector3f(n.x, n.y, n.z).cwiseProduct(normal_factor);
          if (normal.squaredNorm() > 0.0f) normal.normalize();
        }
        mesh.vertices.insert(mesh.vertices.end(),
                             {position.x(), position.y(), position.z(), normal.x(), normal.y(), normal.z()});
        mesh.bounds.extend(position.cast<double>());
      }
    }
  }
  if (mesh.vertices.empty()) {
    const char* message = importer.GetErrorString();
    throw Error(file.string() + ": the mesh has no triangles to draw (only points or lines" +
                (*message != '\0' ? std::string("; assimp: ") + message : "") + ")");
  }
  return mesh;
}

const MeshData& MeshCache::get(const std::filesystem::path& file, const Eigen::Vector3d& scale) {
  std::error_code ignored;  // not canonical (unlikely for a file just resolved): the spelling given
  std::filesystem::path identity = std::filesystem::weakly_canonical(file, ignored);
  if (identity.empty()) identity = file;
  auto key = std::make_pair(identity.string(), std::vector<double>{scale.x(), scale.y(), scale.z()});
  auto found = meshes_.find(key);
  if (found == meshes_.end()) found = meshes_.emplace(std::move(key), load_mesh_file(file, scale)).first;
  return found->second;
}

}  // namespace cartpole
