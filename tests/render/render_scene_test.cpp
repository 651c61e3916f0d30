#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "ccsim/render/image_io.hpp"
#include "ccsim/render/renderer.hpp"
#include "render_test_support.hpp"

namespace ccsim::render {
namespace {

// Golden metric: byte-exact first; else at most 0.01 % of pixels may differ by more than 12 in a channel
// (other CPU feature sets move a few pixels by 1; see docs/render.md).
constexpr int kGoldenThreshold = 12;
constexpr double kGoldenMaxFraction = 1e-4;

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

TEST(RenderScene, MatchesGoldenImage) {
  const std::filesystem::path golden =
      std::filesystem::path(CCSIM_SOURCE_DIR) / "tests" / "golden" / "render_basic_320x240.png";
  Renderer renderer(test::makeConfig(320, 240));
  const Image& actual = renderer.render(test::makeTestScene());
  const char* update = std::getenv("CCSIM_UPDATE_GOLDEN");
  if (update != nullptr && std::string(update) == "1") {
    std::filesystem::create_directories(golden.parent_path());
    writePng(golden.string(), actual, 9);
    GTEST_SKIP() << "regenerated " << golden;
  }
  ASSERT_TRUE(std::filesystem::exists(golden))
      << golden << " is missing; regenerate with CCSIM_UPDATE_GOLDEN=1 (docs/render.md)";
  const Image expected = readPng(golden.string());
  const test::ImageDiff d = test::compareImages(actual, expected, kGoldenThreshold);
  ASSERT_TRUE(d.same_size) << "golden is " << expected.width << "x" << expected.height;
  if (d.identical) return;
  std::cout << "golden " << golden << ": not byte-identical: " << d.describe() << "\n";
  if (d.fraction_over > kGoldenMaxFraction) {
    const std::filesystem::path out_dir = std::filesystem::path(CCSIM_BINARY_DIR) / "render_golden";
    std::filesystem::create_directories(out_dir);
    const auto actual_path = out_dir / "render_basic_320x240.actual.png";
    const auto diff_path = out_dir / "render_basic_320x240.diff.png";
    writePng(actual_path.string(), actual);
    writePng(diff_path.string(), test::diffImage(actual, expected));
    ADD_FAILURE() << "frame differs from " << golden << ": " << d.describe() << "\n  actual: " << actual_path
                  << "\n  diff:   " << diff_path;
  }
}

}  // namespace
}  // namespace ccsim::render
