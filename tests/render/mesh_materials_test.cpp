// Meshes with materials (per-sub-mesh colours from OBJ's .mtl and glTF), meshes without them drawn exactly as the
// built-in shapes, the studio lighting, the solar-array strip and the generated spacecraft meshes (render.look:
// realistic; docs/render.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <numbers>
#include <string>
#include <vector>

#include "ccsim/render/renderer.hpp"
#include "render_test_support.hpp"
#include "test_support.hpp"

namespace ccsim::render {
namespace {

// Looking straight down at the origin from `height_m`, y up in the picture.
SceneSnapshot topDown(double height_m) {
  SceneSnapshot scene;
  scene.camera.eye_m = {0, 0, height_m};
  scene.camera.target_m = {0, 0, 0};
  scene.camera.up = {0, 1, 0};
  scene.camera.fov_y_deg = 40.0;
  return scene;
}

// The pixel (top-down rows) where the world point (x, y, z) appears in a topDown(height_m) picture.
std::array<std::uint8_t, 4> pixelAt(const Image& img, double height_m, double x, double y, double z) {
  const double half_h = (height_m - z) * std::tan(20.0 * std::numbers::pi / 180.0);
  const int px = static_cast<int>(std::lround(img.width / 2.0 + x / half_h * img.height / 2.0));
  const int py = static_cast<int>(std::lround(img.height / 2.0 - y / half_h * img.height / 2.0));
  const std::size_t i = (static_cast<std::size_t>(py) * static_cast<std::size_t>(img.width) + static_cast<std::size_t>(px)) * 4;
  return {img.rgba[i], img.rgba[i + 1], img.rgba[i + 2], img.rgba[i + 3]};
}

// Two boxes side by side in one OBJ, x < 0 in material `left`, x > 0 in `right`.
std::string twoBoxesObj(const std::string& mtllib) {
  std::string obj = mtllib.empty() ? "" : "mtllib " + mtllib + "\n";
  for (int side = 0; side < 2; ++side) {
    const double x0 = side == 0 ? -1.0 : 0.0, x1 = x0 + 1.0;
    for (int k = 0; k < 8; ++k)
      obj += "v " + std::to_string((k & 1) ? x1 : x0) + " " + std::to_string((k & 2) ? 0.5 : -0.5) + " " +
             std::to_string((k & 4) ? 0.5 : -0.5) + "\n";
  }
  obj += "vn 1 0 0\nvn -1 0 0\nvn 0 1 0\nvn 0 -1 0\nvn 0 0 1\nvn 0 0 -1\n";
  // The cube's faces (corner indices 0..7), counter-clockwise from outside, with their normal.
  const int faces[6][5] = {{1, 3, 7, 5, 1}, {0, 4, 6, 2, 2}, {2, 6, 7, 3, 3}, {0, 1, 5, 4, 4}, {4, 5, 7, 6, 5}, {0, 2, 3, 1, 6}};
  for (int side = 0; side < 2; ++side) {
    if (!mtllib.empty()) obj += std::string("usemtl ") + (side == 0 ? "left" : "right") + "\n";
    for (const auto& f : faces) {
      auto ref = [&](int corner) { return std::to_string(side * 8 + corner + 1) + "//" + std::to_string(f[4]); };
      obj += "f " + ref(f[0]) + " " + ref(f[1]) + " " + ref(f[2]) + "\n";
      obj += "f " + ref(f[0]) + " " + ref(f[2]) + " " + ref(f[3]) + "\n";
    }
  }
  return obj;
}

SceneBody meshBody(const std::string& path, std::array<float, 4> rgba) {
  SceneBody b = test::body("mesh", Shape::Mesh, {0, 0, 0.1}, {0.8, 0.4, 0.2}, rgba);
  b.mesh = path;
  return b;
}

TEST(MeshMaterials, EachSubMeshKeepsItsMtlColourTimesTheBodyColour) {
  ccsim::test::TempDir dir;
  dir.write("two.mtl",
            "newmtl left\nKd 0.9 0.1 0.1\nKs 0 0 0\nNs 10\n"
            "newmtl right\nKd 0.1 0.2 0.9\nKs 0 0 0\nNs 10\n");
  const auto path = dir.write("two.obj", twoBoxesObj("two.mtl"));
  Renderer renderer(test::makeConfig(320, 240, 0));
  SceneSnapshot scene = topDown(3.0);
  scene.bodies.push_back(meshBody(path.string(), {1, 1, 1, 1}));
  const Image white = renderer.render(scene);
  const auto left = pixelAt(white, 3.0, -0.2, 0.0, 0.2), right = pixelAt(white, 3.0, 0.2, 0.0, 0.2);
  EXPECT_GT(left[0], 3 * left[2]) << "left box red";
  EXPECT_GT(right[2], 3 * right[0]) << "right box blue";
  // The body's colour multiplies the material's: half the red gives half the red channel (no specular here).
  scene.bodies.back().color_rgba = {0.5f, 1, 1, 1};
  const auto tinted = pixelAt(renderer.render(scene), 3.0, -0.2, 0.0, 0.2);
  EXPECT_NEAR(tinted[0], left[0] / 2.0, 1.5);
  EXPECT_EQ(tinted[2], left[2]);
}

// A glTF 2.0 file: one quad in the xy plane, base colour green, its buffer inline as a data URI.
std::string base64(const std::vector<std::uint8_t>& bytes) {
  static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::uint32_t n = (static_cast<std::uint32_t>(bytes[i]) << 16) |
                            (i + 1 < bytes.size() ? static_cast<std::uint32_t>(bytes[i + 1]) << 8 : 0u) |
                            (i + 2 < bytes.size() ? static_cast<std::uint32_t>(bytes[i + 2]) : 0u);
    out += k[(n >> 18) & 63];
    out += k[(n >> 12) & 63];
    out += i + 1 < bytes.size() ? k[(n >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? k[n & 63] : '=';
  }
  return out;
}

TEST(MeshMaterials, GltfBaseColourIsKept) {
  const std::array<float, 12> positions{-0.5f, -0.5f, 0, 0.5f, -0.5f, 0, 0.5f, 0.5f, 0, -0.5f, 0.5f, 0};
  const std::array<std::uint16_t, 6> indices{0, 1, 2, 0, 2, 3};
  std::vector<std::uint8_t> buffer(sizeof positions + sizeof indices);
  std::memcpy(buffer.data(), positions.data(), sizeof positions);
  std::memcpy(buffer.data() + sizeof positions, indices.data(), sizeof indices);
  const std::string gltf = R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
    "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1, "material": 0}]}],
    "materials": [{"name": "green", "pbrMetallicRoughness": {"baseColorFactor": [0.1, 0.8, 0.2, 1.0],
                   "metallicFactor": 0.0, "roughnessFactor": 0.6}}],
    "buffers": [{"byteLength": )" + std::to_string(buffer.size()) +
                           R"(, "uri": "data:application/octet-stream;base64,)" + base64(buffer) + R"("}],
    "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 48}, {"buffer": 0, "byteOffset": 48, "byteLength": 12}],
    "accessors": [{"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3", "min": [-0.5, -0.5, 0], "max": [0.5, 0.5, 0]},
                  {"bufferView": 1, "componentType": 5123, "count": 6, "type": "SCALAR"}]})";
  ccsim::test::TempDir dir;
  const auto path = dir.write("quad.gltf", gltf);
  Renderer renderer(test::makeConfig(160, 120, 0));
  SceneSnapshot scene = topDown(3.0);
  SceneBody b = test::body("quad", Shape::Mesh, {0, 0, 0.1}, {0.8, 0.8, 0.8}, {1, 1, 1, 1});
  b.mesh = path.string();
  scene.bodies.push_back(b);
  const auto p = pixelAt(renderer.render(scene), 3.0, 0.0, 0.1, 0.1);
  EXPECT_GT(p[1], 2 * p[0]) << int(p[0]) << " " << int(p[1]) << " " << int(p[2]);
  EXPECT_GT(p[1], 2 * p[2]);
}

TEST(MeshMaterials, MeshWithoutMaterialsDrawsExactlyAsTheBuiltInShape) {
  // The unit box as a Shape::Mesh of a cube's size has the built-in box's transform: the same program and
  // vertices must give the same bytes (a mesh without materials, as every plain body, ignores the new inputs).
  Renderer renderer(test::makeConfig(160, 120, 0));
  SceneSnapshot scene = test::makeTestScene();
  scene.bodies.push_back(test::body("cube", Shape::Box, {0.3, -0.4, 0.15}, {0.25, 0.25, 0.25}, {0.2f, 0.8f, 0.3f, 1}));
  const Image as_box = renderer.render(scene);
  scene.bodies.back().shape = Shape::Mesh;
  scene.bodies.back().mesh = std::string(CCSIM_SOURCE_DIR) + "/assets/meshes/unit_box.obj";
  EXPECT_EQ(renderer.render(scene).rgba, as_box.rgba);
  // Relative mesh names are files in the renderer's mesh folder (the generated meshes).
  scene.bodies.back().mesh = "unit_box.obj";
  EXPECT_EQ(renderer.render(scene).rgba, as_box.rgba);
}

TEST(MeshMaterials, StudioLightingAddsTheFillToFacesTurnedFromTheKey) {
  Renderer renderer(test::makeConfig(320, 240, 0));
  SceneSnapshot scene = topDown(3.0);
  // A slab tilted 45 degrees towards +x: its face turned away from the key (upper left), towards the fill.
  SceneBody slab = test::body("slab", Shape::Box, {0, 0, 0.3}, {0.6, 0.6, 0.02}, {0.7f, 0.7f, 0.7f, 1});
  slab.quaternion_wxyz = {std::cos(std::numbers::pi / 8), 0, std::sin(std::numbers::pi / 8), 0};
  scene.bodies.push_back(slab);
  const Image key = renderer.render(scene);
  scene.lighting = Lighting::Studio;
  const Image studio = renderer.render(scene);
  EXPECT_EQ(renderer.render(scene).rgba, studio.rgba);  // deterministic
  const auto k = pixelAt(key, 3.0, 0, 0, 0.3), s = pixelAt(studio, 3.0, 0, 0, 0.3);
  EXPECT_GT(s[0], k[0] + 8) << int(s[0]) << " against " << int(k[0]);
  // The table is lit the same in both.
  EXPECT_EQ(pixelAt(studio, 3.0, 1.1, 0.9, 0), pixelAt(key, 3.0, 1.1, 0.9, 0));
}

TEST(MeshMaterials, SolarArrayStripEndsAtItsNodesAndShowsCells) {
  Renderer renderer(test::makeConfig(640, 480, 0));
  SceneSnapshot scene = topDown(2.0);
  SceneStrip strip;
  for (int i = 0; i <= 10; ++i) strip.nodes_m.push_back({-0.5 + 0.1 * i + 0.02 * std::sin(0.9 * i), 0.0, 0.05});
  strip.width_m = 0.3;
  strip.thickness_m = 0.01;
  strip.color_rgba = {1, 1, 1, 1};
  strip.style = StripStyle::SolarArray;
  scene.strips.push_back(strip);
  const Image ribbon = renderer.render(scene);
  const auto table = pixelAt(ribbon, 2.0, 0.68, 0.4, 0.0);  // off the grid lines, as below
  // Past the last node the table shows (the boxes overlap half a width past the ends; the ribbon does not).
  const auto past_end = pixelAt(ribbon, 2.0, 0.58, 0.1, 0.0);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(past_end[static_cast<std::size_t>(c)], table[static_cast<std::size_t>(c)], 3);
  // Inside: dark blue cells, a bright frame at the edge.
  const auto cell = pixelAt(ribbon, 2.0, -0.07, 0.05, 0.055);
  EXPECT_GT(cell[2], cell[0] + 15);
  EXPECT_LT(cell[0], 60);
  const auto frame = pixelAt(ribbon, 2.0, 0.2, 0.145, 0.055);
  EXPECT_GT(frame[0], 120);
  scene.strips.back().style = StripStyle::Boxes;
  const Image boxes = renderer.render(scene);
  const auto overhang = pixelAt(boxes, 2.0, 0.58, 0.1, 0.0);
  EXPECT_NE(overhang, past_end);
}

// The generated meshes load with their materials (several colours each) through the renderer's mesh folder.
TEST(MeshMaterials, GeneratedSpacecraftMeshesDrawInSeveralColours) {
  Renderer renderer(test::makeConfig(320, 240, 0));
  for (const char* file : {"chaser_bus.obj", "target_bus.obj", "grapple_fixture.obj"}) {
    SCOPED_TRACE(file);
    SceneSnapshot scene = topDown(1.0);
    scene.lighting = Lighting::Studio;
    SceneBody b = test::body(file, Shape::Mesh, {0, 0, 0.06}, {0.4, 0.4, 0.12}, {1, 1, 1, 1});
    b.mesh = file;
    scene.bodies.push_back(b);
    const Image img = renderer.render(scene);
    // Distinct hues on the mesh: count coarse colour bins away from the table's grey.
    std::vector<int> bins;
    for (std::size_t i = 0; i < img.rgba.size(); i += 4) {
      const int r = img.rgba[i], g = img.rgba[i + 1], bl = img.rgba[i + 2];
      const int bin = (r / 64) * 16 + (g / 64) * 4 + bl / 64;
      if (std::find(bins.begin(), bins.end(), bin) == bins.end()) bins.push_back(bin);
    }
    EXPECT_GE(bins.size(), 4u);
  }
}

}  // namespace
}  // namespace ccsim::render
