#pragma once
// Triangle meshes on the GPU: loaded once per path with assimp, or generated (sphere, table quad).
#include <array>
#include <map>
#include <string>
#include <vector>

#include "gl_headers.hpp"

namespace ccsim::render::detail {

struct MeshVertex {
  std::array<float, 3> position;
  std::array<float, 3> normal;
};

// One VAO with interleaved position/normal and 32-bit indices. Requires a current GL context.
class GpuMesh {
 public:
  GpuMesh(const std::vector<MeshVertex>& vertices, const std::vector<GLuint>& indices);
  ~GpuMesh();
  GpuMesh(const GpuMesh&) = delete;
  GpuMesh& operator=(const GpuMesh&) = delete;

  void draw() const;
  // Axis-aligned bounds of the vertices in the mesh's own frame (metres before scaling).
  const std::array<float, 3>& boundsMin() const { return bounds_min_; }
  const std::array<float, 3>& boundsMax() const { return bounds_max_; }

 private:
  GLuint vao_ = 0;
  GLuint vbo_ = 0;
  GLuint ebo_ = 0;
  GLsizei index_count_ = 0;
  std::array<float, 3> bounds_min_{};
  std::array<float, 3> bounds_max_{};
};

// Loads each mesh file once (keyed by its resolved path); node transforms are applied to the vertices.
class MeshCache {
 public:
  // Throws RenderError naming the resolved path if the file is missing, unreadable or holds no triangles.
  const GpuMesh& get(const std::string& path);

 private:
  std::map<std::string, GpuMesh> meshes_;                 // by resolved path
  std::map<std::string, const GpuMesh*, std::less<>> by_request_;  // by path as given: no per-frame resolving
};

// A UV sphere of diameter 1 centred on the origin.
void makeSphere(int slices, int stacks, std::vector<MeshVertex>& vertices, std::vector<GLuint>& indices);
// A square of side 1 in the xy plane, normal +z, centred on the origin.
void makeQuad(std::vector<MeshVertex>& vertices, std::vector<GLuint>& indices);

}  // namespace ccsim::render::detail
