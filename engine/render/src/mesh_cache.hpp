#pragma once
// Triangle meshes on the GPU: loaded once per path with assimp, or generated (sphere, table quad).
#include <array>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "gl_headers.hpp"

namespace ccsim::render::detail {

// Surface patterns drawn procedurally by the materials program (shaders/scene.frag, MATERIALS).
enum class SurfacePattern : int { None = 0, SolarCells = 1 };

struct MeshVertex {
  std::array<float, 3> position;
  std::array<float, 3> normal;
  // Read only by the materials program (GpuMesh::hasMaterials, or the studio lighting); the plain program reads
  // position and normal alone, so these fields do not change how a mesh without materials draws.
  std::array<float, 4> color{1, 1, 1, 1};           // material diffuse x vertex colour; multiplies the body colour
  std::array<float, 4> specular{0.3f, 0.3f, 0.3f, 40.0f};  // specular colour (rgb) and Blinn-Phong exponent
  std::array<float, 3> pattern{0, 0, 0};            // surface coordinates u, v (m) and the SurfacePattern
};

// One VAO with interleaved vertices and 32-bit indices. Requires a current GL context.
class GpuMesh {
 public:
  // `materials`: the vertices carry colours and specular terms of their own (the materials program draws it).
  GpuMesh(const std::vector<MeshVertex>& vertices, const std::vector<GLuint>& indices, bool materials = false);
  ~GpuMesh();
  GpuMesh(const GpuMesh&) = delete;
  GpuMesh& operator=(const GpuMesh&) = delete;

  void draw() const;
  // Replaces the vertices and indices (a mesh rebuilt every frame: the solar array's ribbon).
  void update(const std::vector<MeshVertex>& vertices, const std::vector<GLuint>& indices);
  bool hasMaterials() const { return materials_; }
  // Axis-aligned bounds of the vertices in the mesh's own frame (metres before scaling).
  const std::array<float, 3>& boundsMin() const { return bounds_min_; }
  const std::array<float, 3>& boundsMax() const { return bounds_max_; }

 private:
  void upload(const std::vector<MeshVertex>& vertices, const std::vector<GLuint>& indices, GLenum usage);

  GLuint vao_ = 0;
  GLuint vbo_ = 0;
  GLuint ebo_ = 0;
  GLsizei index_count_ = 0;
  bool materials_ = false;
  std::array<float, 3> bounds_min_{};
  std::array<float, 3> bounds_max_{};
};

// Loads each mesh file once (keyed by its resolved path); node transforms are applied to the vertices. Each
// sub-mesh's material (OBJ's .mtl, glTF's material) becomes its vertices' colour and specular terms: diffuse (or
// glTF's base colour) times any vertex colours, specular colour and shininess (glTF: from metallic and roughness).
// A file whose sub-meshes all use assimp's default material (no .mtl, no glTF material) has no materials.
class MeshCache {
 public:
  // `dir`: where relative paths are resolved (the renderer's mesh folder); absolute paths are used as they are.
  explicit MeshCache(std::string dir = "") : dir_(std::move(dir)) {}
  // Throws RenderError naming the resolved path if the file is missing, unreadable or holds no triangles.
  const GpuMesh& get(const std::string& path);

 private:
  std::string dir_;
  std::map<std::string, GpuMesh> meshes_;                 // by resolved path
  std::map<std::string, const GpuMesh*, std::less<>> by_request_;  // by path as given: no per-frame resolving
};

// A UV sphere of diameter 1 centred on the origin.
void makeSphere(int slices, int stacks, std::vector<MeshVertex>& vertices, std::vector<GLuint>& indices);
// A square of side 1 in the xy plane, normal +z, centred on the origin.
void makeQuad(std::vector<MeshVertex>& vertices, std::vector<GLuint>& indices);

}  // namespace ccsim::render::detail
