#include "render_test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <limits>
#include <numbers>
#include <sstream>
#include <utility>

#include "ccsim/render/image_io.hpp"

namespace ccsim::render::test {

RendererConfig makeConfig(int width_px, int height_px, int msaa_samples) {
  RendererConfig config;
  config.width = width_px;
  config.height = height_px;
  config.msaa_samples = msaa_samples;
  config.fps = 30.0;
  config.shader_dir = std::string(CCSIM_SOURCE_DIR) + "/shaders";
  config.mesh_dir = std::string(CCSIM_SOURCE_DIR) + "/assets/meshes";
  config.font_path = kFontPath;
  config.font_size_px = 15.0f;
  return config;
}

SceneBody body(std::string name, Shape shape, std::array<double, 3> position_m, std::array<double, 3> size_m,
               std::array<float, 4> color_rgba) {
  SceneBody b;
  b.name = std::move(name);
  b.shape = shape;
  b.position_m = position_m;
  b.size_m = size_m;
  b.color_rgba = color_rgba;
  return b;
}

SceneSnapshot makeTestScene() {
  SceneSnapshot scene;
  scene.t_s = 1.25;
  scene.camera.eye_m = {0.4, -1.6, 5.0};
  scene.camera.target_m = {0.0, 0.3, 0.0};
  scene.camera.up = {0, 1, 0};
  scene.camera.fov_y_deg = 40.0;
  const double half_turn_z = std::numbers::pi / 8.0;  // 22.5 degrees about z
  SceneBody base = body("chaser_base", Shape::Box, {-0.8, 0.2, 0.2}, {0.6, 0.6, 0.4}, {0.78f, 0.66f, 0.30f, 1.0f});
  base.quaternion_wxyz = {std::cos(half_turn_z), 0, 0, std::sin(half_turn_z)};
  scene.bodies.push_back(base);
  scene.bodies.push_back(body("link1", Shape::Box, {-0.15, 0.45, 0.2}, {0.8, 0.08, 0.08}, {0.70f, 0.72f, 0.76f, 1.0f}));
  scene.bodies.push_back(body("wheel", Shape::Cylinder, {-0.8, 0.2, 0.45}, {0.3, 0.3, 0.1}, {0.25f, 0.45f, 0.80f, 1.0f}));
  scene.bodies.push_back(body("target", Shape::Cylinder, {0.9, 0.6, 0.2}, {0.7, 0.7, 0.4}, {0.70f, 0.30f, 0.28f, 1.0f}));
  scene.bodies.push_back(
      body("end_effector", Shape::Sphere, {0.3, 0.45, 0.2}, {0.14, 0.14, 0.14}, {0.35f, 0.75f, 0.40f, 1.0f}));
  scene.bodies.push_back(body("ghost", Shape::Box, {0.2, -0.5, 0.15}, {0.4, 0.3, 0.3}, {0.9f, 0.9f, 1.0f, 0.4f}));
  ScenePolyline path;
  for (int k = 0; k <= 40; ++k) {
    const double s = k / 40.0;
    path.points_m.push_back({-0.6 + 1.2 * s, -0.2 + 0.5 * std::sin(std::numbers::pi * s), 0.41});
  }
  path.color_rgba = {1.0f, 0.85f, 0.2f, 1.0f};
  path.width_px = 2.5f;
  scene.polylines.push_back(path);
  scene.caption_lines = {"t = 1.250 s", "contact force 12.3 N"};
  return scene;
}

bool isSingleColour(const Image& image) {
  for (std::size_t i = 4; i < image.rgba.size(); i += 4) {
    if (!std::equal(image.rgba.begin(), image.rgba.begin() + 4, image.rgba.begin() + static_cast<long>(i))) {
      return false;
    }
  }
  return true;
}

void expectMatchesGolden(const Image& actual, const std::string& file_name) {
  const compare::ImageTolerance golden_tolerance;  // threshold 12, at most 1e-4 of the pixels over it
  const std::filesystem::path golden = std::filesystem::path(CCSIM_SOURCE_DIR) / "tests" / "golden" / file_name;
  if (const char* update = std::getenv("CCSIM_UPDATE_GOLDEN"); update != nullptr && std::string(update) == "1") {
    std::filesystem::create_directories(golden.parent_path());
    writePng(golden.string(), actual, 9);
    GTEST_SKIP() << "regenerated " << golden;
  }
  ASSERT_TRUE(std::filesystem::exists(golden))
      << golden << " is missing; regenerate with CCSIM_UPDATE_GOLDEN=1 (docs/render.md)";
  const Image expected = readPng(golden.string());
  const ImageDiff d = compareImages(actual, expected, golden_tolerance.threshold);
  ASSERT_TRUE(d.same_size) << "golden is " << expected.width << "x" << expected.height;
  if (d.identical) return;
  std::cout << "golden " << golden << ": not byte-identical: " << d.describe() << "\n";
  if (!compare::withinTolerance(d, golden_tolerance)) {
    const auto out_dir = std::filesystem::path(CCSIM_BINARY_DIR) / "render_golden";
    std::filesystem::create_directories(out_dir);
    const std::string stem = std::filesystem::path(file_name).stem().string();
    const auto actual_path = out_dir / (stem + ".actual.png");
    const auto diff_path = out_dir / (stem + ".diff.png");
    writePng(actual_path.string(), actual);
    writePng(diff_path.string(), diffImage(actual, expected));
    ADD_FAILURE() << "image differs from " << golden << ": " << d.describe() << "\n  actual: " << actual_path
                  << "\n  diff:   " << diff_path;
  }
}

}  // namespace ccsim::render::test
