// Mesh files (STL, OBJ, COLLADA .dae, and whatever else assimp reads) as triangle lists in the
// layout GpuMesh uploads: positions in metres in the mesh's own frame (the URDF visual frame)
// with the URDF <mesh scale> applied, and unit normals.
#pragma once

#include <Eigen/Geometry>
#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace cartpole {

struct MeshData {
  std::vector<float> vertices;  // x y z nx ny nz per vertex, three vertices per triangle
  Eigen::AlignedBox3d bounds;   // of the positions

  size_t triangle_count() const { return vertices.size() / 18; }
  // Vertex i's position (i < 3 * triangle_count()).
  Eigen::Vector3d position(size_t i) const {
    return Eigen::Vector3f(vertices[6 * i], vertices[6 * i + 1], vertices[6 * i + 2]).cast<double>();
  }
};

// Reads `file` and scales it by `scale` (per axis; a mirroring scale keeps the faces' winding
// outward). Throws cartpole::Error naming the file and assimp's own message for a file assimp
// cannot read, and for a file without triangles (only points or lines, or nothing).
MeshData load_mesh_file(const std::filesystem::path& file, const Eigen::Vector3d& scale);

// Loads each (file, scale) once, however many visuals use it.
class MeshCache {
 public:
  const MeshData& get(const std::filesystem::path& file, const Eigen::Vector3d& scale);
  size_t size() const { return meshes_.size(); }

 private:
  std::map<std::pair<std::string, std::vector<double>>, MeshData> meshes_;
};

}  // namespace cartpole
