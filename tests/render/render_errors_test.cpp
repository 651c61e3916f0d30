#include <gtest/gtest.h>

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

}  // namespace
}  // namespace ccsim::render
