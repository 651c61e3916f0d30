#include "mesh_cache.hpp"

#include <assimp/material.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <assimp/Importer.hpp>
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string_view>

#include "ccsim/render/renderer.hpp"
#include "shader.hpp"

namespace ccsim::render::detail {

GpuMesh::GpuMesh(const std::vector<MeshVertex>& vertices, const std::vector<GLuint>& indices, bool materials)
    : materials_(materials) {
  glGenVertexArrays(1, &vao_);
  glGenBuffers(1, &vbo_);
  glGenBuffers(1, &ebo_);
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ebo_);
  upload(vertices, indices, GL_STATIC_DRAW);
  const auto attribute = [](GLuint location, GLint size, std::size_t offset) {
    glEnableVertexAttribArray(location);
    glVertexAttribPointer(location, size, GL_FLOAT, GL_FALSE, sizeof(MeshVertex), reinterpret_cast<const void*>(offset));
  };
  attribute(0, 3, offsetof(MeshVertex, position));
  attribute(1, 3, offsetof(MeshVertex, normal));
  attribute(2, 4, offsetof(MeshVertex, color));
  attribute(3, 4, offsetof(MeshVertex, specular));
  attribute(4, 3, offsetof(MeshVertex, pattern));
  glBindVertexArray(0);
}

void GpuMesh::upload(const std::vector<MeshVertex>& vertices, const std::vector<GLuint>& indices, GLenum usage) {
  index_count_ = static_cast<GLsizei>(indices.size());
  bounds_min_ = {INFINITY, INFINITY, INFINITY};
  bounds_max_ = {-INFINITY, -INFINITY, -INFINITY};
  for (const auto& v : vertices) {
    for (int i = 0; i < 3; ++i) {
      bounds_min_[i] = std::min(bounds_min_[i], v.position[i]);
      bounds_max_[i] = std::max(bounds_max_[i], v.position[i]);
    }
  }
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(MeshVertex)), vertices.data(), usage);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(indices.size() * sizeof(GLuint)), indices.data(),
               usage);
}

void GpuMesh::update(const std::vector<MeshVertex>& vertices, const std::vector<GLuint>& indices) {
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  upload(vertices, indices, GL_STREAM_DRAW);  // the element buffer is the VAO's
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

// A material's colour and specular terms; `found` is false for assimp's default material (a file without any).
struct Material {
  bool found = false;
  std::array<float, 4> color{1, 1, 1, 1};
  std::array<float, 4> specular{0.3f, 0.3f, 0.3f, 40.0f};
};

Material readMaterial(const aiMaterial& m) {
  Material out;
  aiString name;
  if (m.Get(AI_MATKEY_NAME, name) == AI_SUCCESS && std::string_view(name.C_Str()) == AI_DEFAULT_MATERIAL_NAME)
    return out;
  out.found = true;
  aiColor4D c;
  if (m.Get(AI_MATKEY_BASE_COLOR, c) == AI_SUCCESS || m.Get(AI_MATKEY_COLOR_DIFFUSE, c) == AI_SUCCESS)
    out.color = {c.r, c.g, c.b, 1.0f};
  float opacity = 1.0f;
  if (m.Get(AI_MATKEY_OPACITY, opacity) == AI_SUCCESS) out.color[3] = std::clamp(opacity, 0.0f, 1.0f);
  aiColor3D ks;
  float shininess = 0.0f, metallic = 0.0f, roughness = 0.0f;
  if (m.Get(AI_MATKEY_COLOR_SPECULAR, ks) == AI_SUCCESS) {
    out.specular = {ks.r, ks.g, ks.b, out.specular[3]};
    if (m.Get(AI_MATKEY_SHININESS, shininess) == AI_SUCCESS && shininess > 0.0f)
      out.specular[3] = std::clamp(shininess, 1.0f, 512.0f);
  } else if (m.Get(AI_MATKEY_ROUGHNESS_FACTOR, roughness) == AI_SUCCESS) {
    // glTF's metallic-roughness: a metal's highlight takes its base colour; the exponent from the roughness.
    if (m.Get(AI_MATKEY_METALLIC_FACTOR, metallic) != AI_SUCCESS) metallic = 1.0f;  // glTF's default
    metallic = std::clamp(metallic, 0.0f, 1.0f);
    for (int i = 0; i < 3; ++i)
      out.specular[static_cast<std::size_t>(i)] = 0.04f + metallic * (out.color[static_cast<std::size_t>(i)] - 0.04f);
    const float r2 = std::max(roughness * roughness, 0.03f);
    out.specular[3] = std::clamp(2.0f / (r2 * r2) - 2.0f, 1.0f, 512.0f);
  }
  return out;
}

void appendNode(const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent,
                std::vector<MeshVertex>& vertices, std::vector<GLuint>& indices, bool& materials) {
  const aiMatrix4x4 transform = parent * node.mTransformation;
  aiMatrix3x3 normal_matrix(transform);
  normal_matrix.Inverse().Transpose();
  for (unsigned m = 0; m < node.mNumMeshes; ++m) {
    const aiMesh& mesh = *scene.mMeshes[node.mMeshes[m]];
    if ((mesh.mPrimitiveTypes & aiPrimitiveType_TRIANGLE) == 0) continue;
    const Material material =
        mesh.mMaterialIndex < scene.mNumMaterials ? readMaterial(*scene.mMaterials[mesh.mMaterialIndex]) : Material{};
    const bool vertex_colors = mesh.HasVertexColors(0);
    materials = materials || material.found || vertex_colors;
    const auto base = static_cast<GLuint>(vertices.size());
    for (unsigned i = 0; i < mesh.mNumVertices; ++i) {
      const aiVector3D p = transform * mesh.mVertices[i];
      aiVector3D n = mesh.HasNormals() ? normal_matrix * mesh.mNormals[i] : aiVector3D(0, 0, 1);
      n.Normalize();
      MeshVertex v{{p.x, p.y, p.z}, {n.x, n.y, n.z}};
      v.color = material.color;
      v.specular = material.specular;
      if (vertex_colors) {
        const aiColor4D& c = mesh.mColors[0][i];
        v.color = {v.color[0] * c.r, v.color[1] * c.g, v.color[2] * c.b, v.color[3] * c.a};
      }
      vertices.push_back(v);
    }
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines left over after triangulation
      for (unsigned k = 0; k < 3; ++k) indices.push_back(base + face.mIndices[k]);
    }
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c)
    appendNode(scene, *node.mChildren[c], transform, vertices, indices, materials);
}

}  // namespace

const GpuMesh& MeshCache::get(const std::string& path) {
  if (auto it = by_request_.find(path); it != by_request_.end()) return *it->second;
  const std::string resolved = resolvePath(std::filesystem::path(path).is_absolute() ? "" : dir_, path);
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
  bool materials = false;
  appendNode(*scene, *scene->mRootNode, aiMatrix4x4(), vertices, indices, materials);
  if (indices.empty()) throw RenderError("mesh " + resolved + " contains no triangles");
  auto [it, inserted] = meshes_.try_emplace(resolved, vertices, indices, materials);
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
