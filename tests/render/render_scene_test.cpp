#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>

#include "ccsim/render/image_io.hpp"
#include "ccsim/render/renderer.hpp"
#include "render_test_support.hpp"

namespace ccsim::render {
namespace {

TEST(RenderScene, FrameIsNotASingleColour) {
  Renderer renderer(test::makeConfig(320, 240));
  const Image& image = renderer.render(test::makeTestScene());
  ASSERT_EQ(image.rgba.size(), 320u * 240u * 4u);
  EXPECT_FALSE(test::isSingleColour(image));
  for (std::size_t i = 3; i < image.rgba.size(); i += 4) ASSERT_EQ(image.rgba[i], 255) << "alpha at " << i / 4;
}

TEST(RenderScene, RepeatedAndSecondInstanceAreByteIdentical) {
  const SceneSnapshot scene = test::makeTestScene();
  Image first;
  {
    Renderer renderer(test::makeConfig(320, 240));
    first = renderer.render(scene);
    EXPECT_EQ(renderer.render(scene).rgba, first.rgba) << "second frame differs from the first";
  }
  Renderer other(test::makeConfig(320, 240));
  EXPECT_EQ(other.render(scene).rgba, first.rgba) << "a fresh Renderer draws a different frame";
}

TEST(RenderScene, CaptionIsDrawn) {
  Renderer renderer(test::makeConfig(320, 240));
  SceneSnapshot scene = test::makeTestScene();
  const Image with_caption = renderer.render(scene);
  scene.caption_lines.clear();
  const Image& without = renderer.render(scene);
  const test::ImageDiff d = test::compareImages(with_caption, without, 0);
  ASSERT_FALSE(d.identical);
  // The caption sits in the top-left corner.
  EXPECT_LT(d.max_x, 200);
  EXPECT_LT(d.max_y, 80);
}

TEST(RenderScene, BodiesMoveThePicture) {
  Renderer renderer(test::makeConfig(160, 120));
  SceneSnapshot scene = test::makeTestScene();
  const Image before = renderer.render(scene);
  scene.bodies[0].position_m[0] += 0.2;
  EXPECT_NE(renderer.render(scene).rgba, before.rgba);
}

RendererConfig fxaaConfig(int width_px, int height_px) {
  RendererConfig c = test::makeConfig(width_px, height_px, 0);
  c.fxaa = true;
  return c;
}

TEST(RenderScene, MatchesGoldenImage) {
  Renderer renderer(test::makeConfig(320, 240));  // 4x MSAA
  test::expectMatchesGolden(renderer.render(test::makeTestScene()), "render_basic_320x240.png");
}

TEST(RenderScene, MatchesGoldenImageWithFxaa) {
  Renderer renderer(fxaaConfig(320, 240));
  test::expectMatchesGolden(renderer.render(test::makeTestScene()), "render_fxaa_320x240.png");
}

// FXAA changes only the rectangle that holds the bodies (the table's grid is anti-aliased in its shader),
// changes it (edges are softened), and leaves flat regions inside it alone.
TEST(RenderScene, FxaaSoftensEdgesInsideTheBodiesRectangleOnly) {
  SceneSnapshot scene = test::makeTestScene();
  scene.caption_lines.clear();
  scene.panels.clear();
  Renderer plain(test::makeConfig(320, 240, 0));
  const Image a = plain.render(scene);
  Renderer fxaa(fxaaConfig(320, 240));
  const Image& b = fxaa.render(scene);
  const test::ImageDiff d = test::compareImages(b, a, 0);
  ASSERT_FALSE(d.identical) << "FXAA changed nothing";
  std::cout << "FXAA vs no anti-aliasing: " << d.describe() << "\n";
  // Edge pixels change; the share of changed pixels stays that of edges, not of the whole frame.
  EXPECT_LT(d.fraction_over, 0.15) << d.describe();
  // The test scene keeps to the middle of the frame: the left and bottom borders (table only) are untouched.
  EXPECT_GT(d.min_x, 8) << d.describe();
  EXPECT_LT(d.max_y, 240 - 8) << d.describe();
}

}  // namespace
}  // namespace ccsim::render
