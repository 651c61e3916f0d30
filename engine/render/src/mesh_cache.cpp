#include "mesh_cache.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <assimp/Importer.hpp>
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "ccsim/render/renderer.hpp"
#include "shader.hpp"

namespace ccsim::render::detail {

GpuMesh::GpuMesh(const std::vector<MeshVertex>& vertices, const std::vector<GLuint>& indices)
    : index_count_(static_cast<GLsizei>(indices.size())) {
  bounds_min_ = {INFINITY, INFINITY, INFINITY};
  bounds_max_ = {-INFINITY, -INFINITY, -INFINITY};
  for (const auto& v : vertices) {
    for (int i = 0; i < 3; ++i) {
      bounds_min_[i] = std::min(bounds_min_[i], v.position[i]);
      bounds_max_[i] = std::max(bounds_max_[i], v.position[i]);
    }
  }
  glGenVertexArrays(1, &vao_);
  glGenBuffers(1, &vbo_);
  glGenBuffers(1, &ebo_);
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(MeshVertex)), vertices.data(),
               GL_STATIC_DRAW);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ebo_);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(indices.size() * sizeof(GLuint)), indices.data(),
               GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(MeshVertex),
                        reinterpret_cast<const void*>(offsetof(MeshVertex, position)));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(MeshVertex),
                        reinterpret_cast<const void*>(offsetof(MeshVertex, normal)));
  glBindVertexArray(0);
}

GpuMesh::~GpuMesh() {
  glDeleteBuffers(1, &ebo_);
  glDeleteBuffers(1, &vbo_);
  glDeleteVertexArrays(1, &vao_);
}

void GpuMesh::draw() const {
  glBindVertexArray(vao_);
  glDrawElements(GL_TRIANGLES, index_count_, GL_UNSIGNED_INT, nullptr);
}

namespace {

void appendNode(const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent,
                std::vector<MeshVertex>& vertices, std::vector<GLuint>& indices) {
  const aiMatrix4x4 transform = parent * node.mTransformation;
  aiMatrix3x3 normal_matrix(transform);
  normal_matrix.Inverse().Transpose();
  for (unsigned m = 0; m < node.mNumMeshes; ++m) {
    const aiMesh& mesh = *scene.mMeshes[node.mMeshes[m]];
    if ((mesh.mPrimitiveTypes & aiPrimitiveType_TRIANGLE) == 0) continue;
    const auto base = static_cast<GLuint>(vertices.size());
    for (unsigned i = 0; i < mesh.mNumVertices; ++i) {
      const aiVector3D p = transform * mesh.mVertices[i];
      aiVector3D n = mesh.HasNormals() ? normal_matrix * mesh.mNormals[i] : aiVector3D(0, 0, 1);
      n.Normalize();
      vertices.push_back({{p.x, p.y, p.z}, {n.x, n.y, n.z}});
    }
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines left over after triangulation
      for (unsigned k = 0; k < 3; ++k) indices.push_back(base + face.mIndices[k]);
    }
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c) appendNode(scene, *node.mChildren[c], transform, vertices, indices);
}

}  // namespace

const GpuMesh& MeshCache::get(const std::string& path) {
  if (auto it = by_request_.find(path); it != by_request_.end()) return *it->second;
  const std::string resolved = resolvePath("", path);
  if (auto it = meshes_.find(resolved); it != meshes_.end()) {
    by_request_.emplace(path, &it->second);
    return it->second;
  }

  std::error_code ec;
  if (!std::filesystem::is_regular_file(resolved, ec)) throw RenderError("mesh file not found: " + resolved);
  if (!std::ifstream(resolved, std::ios::binary)) throw RenderError("cannot read mesh file: " + resolved);
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(
      resolved, aiProcess_Triangulate | aiProcess_GenSmoothNormals | aiProcess_JoinIdenticalVertices |
                    aiProcess_SortByPType);
  if (scene == nullptr || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) != 0 || scene->mRootNode == nullptr) {
    throw RenderError("cannot load mesh " + resolved + ": " + importer.GetErrorString());
  }
  std::vector<MeshVertex> vertices;
  std::vector<GLuint> indices;
  appendNode(*scene, *scene->mRootNode, aiMatrix4x4(), vertices, indices);
  if (indices.empty()) throw RenderError("mesh " + resolved + " contains no triangles");
  auto [it, inserted] = meshes_.try_emplace(resolved, vertices, indices);
  by_request_.emplace(path, &it->second);
  return it->second;
}

void makeSphere(int slices, int stacks, std::vector<MeshVertex>& vertices, std::vector<GLuint>& indices) {
  vertices.clear();
  indices.clear();
  const double pi = std::numbers::pi;
  for (int j = 0; j <= stacks; ++j) {
    const double theta = pi * j / stacks;  // from +z down to -z
    for (int i = 0; i <= slices; ++i) {
      const double phi = 2.0 * pi * i / slices;
      const std::array<float, 3> n{static_cast<float>(std::sin(theta) * std::cos(phi)),
                                   static_cast<float>(std::sin(theta) * std::sin(phi)),
                                   static_cast<float>(std::cos(theta))};
      vertices.push_back({{0.5f * n[0], 0.5f * n[1], 0.5f * n[2]}, n});
    }
  }
  const auto row = static_cast<GLuint>(slices + 1);
  for (int j = 0; j < stacks; ++j) {
    for (int i = 0; i < slices; ++i) {
      const GLuint a = static_cast<GLuint>(j) * row + static_cast<GLuint>(i);
      const GLuint b = a + row;
      // Counter-clockwise seen from outside.
      indices.insert(indices.end(), {a, b, b + 1, a, b + 1, a + 1});
    }
  }
}

void makeQuad(std::vector<MeshVertex>& vertices, std::vector<GLuint>& indices) {
  vertices = {{{-0.5f, -0.5f, 0}, {0, 0, 1}},
              {{0.5f, -0.5f, 0}, {0, 0, 1}},
              {{0.5f, 0.5f, 0}, {0, 0, 1}},
              {{-0.5f, 0.5f, 0}, {0, 0, 1}}};
  indices = {0, 1, 2, 0, 2, 3};
}

}  // namespace ccsim::render::detail
