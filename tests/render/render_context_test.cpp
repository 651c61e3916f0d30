#include <gtest/gtest.h>

#include <cstdlib>
#include <optional>

#include "ccsim/render/renderer.hpp"
#include "render_test_support.hpp"

namespace ccsim::render {
namespace {

TEST(RenderContext, StartsOnLlvmpipeWithRequestedSamples) {
  Renderer renderer(test::makeConfig(64, 48, 4));
  const ContextInfo& info = renderer.info();
  EXPECT_NE(info.renderer.find("llvmpipe"), std::string::npos) << info.renderer;
  EXPECT_EQ(info.samples, 4);
  EXPECT_FALSE(info.version.empty());
}

TEST(RenderContext, DisablesMesaShaderCache) {
  Renderer renderer(test::makeConfig(16, 16, 0));
  const char* value = std::getenv("MESA_SHADER_CACHE_DISABLE");
  ASSERT_NE(value, nullptr);
}

// An unknown GALLIUM_DRIVER segfaults inside Mesa: it must be refused before context creation.
TEST(RenderContext, RefusesUnknownGalliumDriver) {
  const char* old = std::getenv("GALLIUM_DRIVER");
  const std::optional<std::string> saved = old != nullptr ? std::optional<std::string>(old) : std::nullopt;
  setenv("GALLIUM_DRIVER", "no-such-driver", 1);
  try {
    Renderer renderer(test::makeConfig(16, 16, 0));
    ADD_FAILURE() << "no RenderError";
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find("no-such-driver"), std::string::npos) << e.what();
  }
  if (saved) {
    setenv("GALLIUM_DRIVER", saved->c_str(), 1);
  } else {
    unsetenv("GALLIUM_DRIVER");
  }
}

TEST(RenderContext, MsaaOffReportsNoSamples) {
  Renderer renderer(test::makeConfig(64, 48, 0));
  EXPECT_EQ(renderer.info().samples, 0);
  const Image& image = renderer.render(test::makeTestScene());
  EXPECT_EQ(image.width, 64);
  EXPECT_EQ(image.height, 48);
  EXPECT_FALSE(test::isSingleColour(image));
}

TEST(RenderContext, RejectsMoreThanFourSamples) {
  EXPECT_THROW(Renderer(test::makeConfig(64, 48, 8)), RenderError);
}

// llvmpipe only has 4x: a request it rounds up must fail loudly, never change the picture silently.
TEST(RenderContext, SampleCountIsExactOrAnError) {
  try {
    Renderer renderer(test::makeConfig(64, 48, 2));
    EXPECT_EQ(renderer.info().samples, 2);
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find("MSAA samples"), std::string::npos) << e.what();
  }
}

TEST(RenderContext, RejectsEmptySize) {
  EXPECT_THROW(Renderer(test::makeConfig(0, 48, 4)), RenderError);
}

TEST(RenderContext, TwoRenderersCoexist) {
  Renderer a(test::makeConfig(64, 48, 4));
  Renderer b(test::makeConfig(80, 60, 0));
  const SceneSnapshot scene = test::makeTestScene();
  const Image first = a.render(scene);
  EXPECT_EQ(b.render(scene).width, 80);
  EXPECT_EQ(a.render(scene).rgba, first.rgba);  // switching contexts changes nothing
}

}  // namespace
}  // namespace ccsim::render
