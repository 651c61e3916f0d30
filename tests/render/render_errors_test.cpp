#include <gtest/gtest.h>

#include <fstream>

#include <cstdio>

#include <filesystem>
#include <string>

#include "ccsim/render/renderer.hpp"
#include "render_test_support.hpp"
#include "test_support.hpp"

namespace ccsim::render {
namespace {

// Runs `fn`, expects a RenderError and returns its message.
template <typename Fn>
std::string renderErrorOf(Fn&& fn) {
  try {
    fn();
  } catch (const RenderError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no RenderError thrown";
  return {};
}

TEST(RenderErrors, MissingShaderDirNamesResolvedPath) {
  ccsim::test::TempDir dir;
  RendererConfig config = test::makeConfig(32, 32);
  config.shader_dir = (dir.path() / "no_shaders").string();
  const std::string message = renderErrorOf([&] { Renderer r(config); });
  EXPECT_NE(message.find((dir.path() / "no_shaders" / "scene.vert").string()), std::string::npos) << message;
}

TEST(RenderErrors, BrokenShaderReportsPathAndLog) {
  ccsim::test::TempDir dir;
  for (const char* name : {"scene.vert", "scene.frag", "shadow.vert", "shadow.frag", "line.vert", "line.geom",
                           "line.frag"}) {
    std::filesystem::copy_file(std::filesystem::path(CCSIM_SOURCE_DIR) / "shaders" / name, dir.path() / name);
  }
  dir.write("shadow.frag", "#version 330 core\nvoid main() { this is not glsl; }\n");
  RendererConfig config = test::makeConfig(32, 32);
  config.shader_dir = dir.path().string();
  const std::string message = renderErrorOf([&] { Renderer r(config); });
  EXPECT_NE(message.find((dir.path() / "shadow.frag").string()), std::string::npos) << message;
  EXPECT_NE(message.find("error"), std::string::npos) << "no GL info log in: " << message;
}

TEST(RenderErrors, MissingFontNamesPath) {
  RendererConfig config = test::makeConfig(32, 32);
  config.font_path = "/nonexistent/fonts/NoSuchFont.ttf";
  const std::string message = renderErrorOf([&] { Renderer r(config); });
  EXPECT_NE(message.find("/nonexistent/fonts/NoSuchFont.ttf"), std::string::npos) << message;
}

// ImGui asserts (aborting the process) on a file that is not a font; the renderer refuses it first: a text
// file, and a real font cut to its first 2000 bytes (the table directory survives, the tables do not).
TEST(RenderErrors, CorruptFontNamesPathInsteadOfAborting) {
  ccsim::test::TempDir dir;
  const auto text = dir.write("text.ttf", std::string(200, 'x'));
  std::ifstream real(test::kFontPath, std::ios::binary);
  std::string head(2000, '\0');
  real.read(head.data(), static_cast<std::streamsize>(head.size()));
  ASSERT_EQ(real.gcount(), 2000);
  const auto truncated = dir.write("truncated.ttf", head);
  for (const auto& path : {text, truncated}) {
    RendererConfig config = test::makeConfig(32, 32);
    config.font_path = path.string();
    const std::string message = renderErrorOf([&] { Renderer r(config); });
    EXPECT_NE(message.find("not a TrueType/OpenType font: " + path.string()), std::string::npos) << message;
  }
}

TEST(RenderErrors, MissingUnitMeshDirNamesPath) {
  ccsim::test::TempDir dir;
  RendererConfig config = test::makeConfig(32, 32);
  config.mesh_dir = dir.path().string();
  const std::string message = renderErrorOf([&] { Renderer r(config); });
  EXPECT_NE(message.find((dir.path() / "unit_box.obj").string()), std::string::npos) << message;
}

TEST(RenderErrors, MissingBodyMeshNamesPath) {
  ccsim::test::TempDir dir;
  Renderer renderer(test::makeConfig(32, 32));
  SceneSnapshot scene = test::makeTestScene();
  SceneBody body;
  body.name = "panel";
  body.shape = Shape::Mesh;
  body.mesh = (dir.path() / "missing_panel.obj").string();
  scene.bodies.push_back(body);
  const std::string message = renderErrorOf([&] { renderer.render(scene); });
  EXPECT_NE(message.find(body.mesh), std::string::npos) << message;
}

TEST(RenderErrors, CorruptMeshNamesPath) {
  ccsim::test::TempDir dir;
  const auto path = dir.write("corrupt.glb", "glTF this is not a binary glTF file");
  Renderer renderer(test::makeConfig(32, 32));
  SceneSnapshot scene = test::makeTestScene();
  SceneBody body;
  body.shape = Shape::Mesh;
  body.mesh = path.string();
  scene.bodies.push_back(body);
  const std::string message = renderErrorOf([&] { renderer.render(scene); });
  EXPECT_NE(message.find(path.string()), std::string::npos) << message;
}

TEST(RenderErrors, CustomMeshRendersAndIsCached) {
  Renderer renderer(test::makeConfig(64, 48));
  SceneSnapshot scene = test::makeTestScene();
  SceneBody body;
  body.shape = Shape::Mesh;
  body.mesh = std::string(CCSIM_SOURCE_DIR) + "/assets/meshes/unit_cylinder.obj";
  body.size_m = {0.3, 0.3, 0.3};
  scene.bodies.push_back(body);
  const Image first = renderer.render(scene);
  EXPECT_EQ(renderer.render(scene).rgba, first.rgba);
}

// A mesh is fitted into the body's size: scaled uniformly and its bounds centred on the body's origin. The
// unit box moved to [2, 3]^3 (off-centre, side 1), fitted into a 0.25 m cube, draws the same picture as the
// built-in box of that size at the same place, up to float rounding of the offset (the golden metric).
TEST(RenderErrors, MeshIsFittedIntoTheBodySize) {
  ccsim::test::TempDir dir;
  // The project's unit box (flat normals) with every vertex moved by +2.5 m: only the fit differs.
  std::ifstream unit(std::string(CCSIM_SOURCE_DIR) + "/assets/meshes/unit_box.obj");
  std::string obj, line;
  while (std::getline(unit, line)) {
    double x = 0, y = 0, z = 0;
    if (line.rfind("v ", 0) == 0 && std::sscanf(line.c_str(), "v %lf %lf %lf", &x, &y, &z) == 3) {
      obj += "v " + std::to_string(x + 2.5) + " " + std::to_string(y + 2.5) + " " + std::to_string(z + 2.5) + "\n";
    } else {
      obj += line + "\n";
    }
  }
  const auto path = dir.write("offset_box.obj", obj);
  Renderer renderer(test::makeConfig(160, 120, 0));
  SceneSnapshot scene = test::makeTestScene();
  scene.bodies.push_back(
      test::body("fitted", Shape::Box, {0.3, -0.4, 0.15}, {0.25, 0.25, 0.25}, {0.2f, 0.8f, 0.3f, 1.0f}));
  const Image as_box = renderer.render(scene);
  scene.bodies.back().shape = Shape::Mesh;
  scene.bodies.back().mesh = path.string();
  const Image& as_mesh = renderer.render(scene);
  const test::ImageDiff d = test::compareImages(as_mesh, as_box, 12);
  EXPECT_LE(d.fraction_over, 1e-4) << d.describe();
  // And it is drawn at all: without the body the picture differs.
  scene.bodies.pop_back();
  EXPECT_NE(renderer.render(scene).rgba, as_box.rgba);
}

TEST(RenderErrors, PreloadedCorruptMeshNamesLabelAndPath) {
  ccsim::test::TempDir dir;
  const auto path = dir.write("corrupt.obj", "f 1 2 3\nnot an obj\n");
  RendererConfig config = test::makeConfig(32, 32);
  config.preload_meshes = {{"scenario.yaml:7:13: render.meshes.target", path.string()}};
  const std::string message = renderErrorOf([&] { Renderer r(config); });
  EXPECT_NE(message.find("scenario.yaml:7:13: render.meshes.target: "), std::string::npos) << message;
  EXPECT_NE(message.find(path.string()), std::string::npos) << message;
}

}  // namespace
}  // namespace ccsim::render
