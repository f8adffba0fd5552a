// Unit primitives as GPU triangle meshes (position + normal), scaled and placed by a model
// matrix: box (1 m cube, centred), cylinder (radius 1, length 1 along z, centred), sphere
// (radius 1), cone (base radius 1 at z = 0, apex at z = 1). URDF box/cylinder/sphere visuals map
// onto the first three; arrows are a cylinder shaft and a cone head.
#pragma once

#include <vector>

namespace cartpole {

class GpuMesh {
 public:
  // `vertices`: x y z nx ny nz per vertex, three vertices per triangle.
  explicit GpuMesh(const std::vector<float>& vertices);
  ~GpuMesh();
  GpuMesh(const GpuMesh&) = delete;
  GpuMesh& operator=(const GpuMesh&) = delete;
  void draw() const;

 private:
  unsigned vertex_array_ = 0;
  unsigned vertex_buffer_ = 0;
  int vertex_count_ = 0;
};

std::vector<float> unit_box_vertices();
std::vector<float> unit_cylinder_vertices(int segments);
std::vector<float> unit_sphere_vertices(int rings, int segments);
std::vector<float> unit_cone_vertices(int segments);

}  // namespace cartpole
