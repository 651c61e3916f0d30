// Plot panels: tick maths, drawing as overlay panels and as standalone figures, a golden image and determinism.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "ccsim/render/image_io.hpp"
#include "ccsim/plot/plot.hpp"
#include "ccsim/render/renderer.hpp"
#include "render_test_support.hpp"

namespace ccsim::render {
namespace {

plot::Panel forcePanel(float x, float y, float w, float h, plot::Theme theme) {
  plot::Panel p;
  p.x_px = x;
  p.y_px = y;
  p.width_px = w;
  p.height_px = h;
  p.title = "Contact force";
  p.y_label = "F (N)";
  p.theme = theme;
  plot::Series truth, measured, desired;
  truth.label = "true";
  truth.color_rgba = {0.35f, 0.68f, 1.0f, 1};
  measured.label = "measured";
  measured.color_rgba = {0.90f, 0.50f, 0.05f, 1};
  desired.label = "desired f_d";
  desired.dashed = true;
  desired.color_rgba = theme == plot::Theme::Dark ? std::array<float, 4>{0.92f, 0.92f, 0.95f, 1}
                                                : std::array<float, 4>{0.15f, 0.15f, 0.18f, 1};
  for (int i = 0; i <= 400; ++i) {
    const float t = static_cast<float>(i) * 0.01f;
    const float f = t < 1.0f ? 0.0f : 5.0f * (1.0f - std::exp(-(t - 1.0f) * 3.0f));
    truth.x.push_back(t);
    truth.y.push_back(f);
    measured.x.push_back(t);
    measured.y.push_back(f + 0.3f * std::sin(t * 40.0f));
    desired.x.push_back(t);
    desired.y.push_back(t < 1.0f ? 0.0f : 5.0f);
  }
  p.series = {truth, measured, desired};
  p.cursor_x = 3.0;
  return p;
}

SceneSnapshot overlayScene() {
  SceneSnapshot scene = test::makeTestScene();
  scene.panels.push_back(forcePanel(170, 8, 142, 120, plot::Theme::Dark));
  scene.panels.back().font_scale = 0.7f;
  plot::Panel empty;
  empty.x_px = 170;
  empty.y_px = 134;
  empty.width_px = 142;
  empty.height_px = 80;
  empty.font_scale = 0.7f;
  empty.title = "EE error";
  empty.y_label = "error (mm)";
  empty.no_data_text = "no data";
  scene.panels.push_back(empty);
  SceneStrip strip;
  strip.name = "panel";
  for (int i = 0; i <= 8; ++i)
    strip.nodes_m.push_back({0.2 + 0.06 * i, -0.5 + 0.02 * std::sin(i * 0.8), 0.05});
  scene.strips.push_back(strip);
  return scene;
}

TEST(PlotRender, OverlayPanelsAreDrawnWhereAsked) {
  Renderer renderer(test::makeConfig(320, 240));
  SceneSnapshot scene = overlayScene();
  scene.strips.clear();
  const Image with_panels = renderer.render(scene);
  scene.panels.clear();
  const test::ImageDiff d = test::compareImages(with_panels, renderer.render(scene), 0);
  ASSERT_FALSE(d.identical);
  EXPECT_GE(d.min_x, 170);
  EXPECT_GE(d.min_y, 8);
  EXPECT_LE(d.max_x, 170 + 142);
  EXPECT_LE(d.max_y, 134 + 80);
}

TEST(PlotRender, StripIsDrawn) {
  Renderer renderer(test::makeConfig(160, 120));
  SceneSnapshot scene = test::makeTestScene();
  const Image without = renderer.render(scene);
  scene.strips = overlayScene().strips;
  EXPECT_NE(renderer.render(scene).rgba, without.rgba);
}

TEST(PlotRender, OverlayMatchesGoldenImage) {
  Renderer renderer(test::makeConfig(320, 240));
  test::expectMatchesGolden(renderer.render(overlayScene()), "render_overlay_320x240.png");
}

TEST(PlotRender, StandaloneFigureMatchesGoldenImage) {
  Renderer renderer(test::makeConfig(480, 320));
  const Image& img = renderer.renderPlots({forcePanel(8, 34, 464, 278, plot::Theme::Light)}, {1, 1, 1}, {"Fig. 4"});
  EXPECT_FALSE(test::isSingleColour(img));
  EXPECT_EQ(img.rgba[0], 255) << "white paper background";
  test::expectMatchesGolden(img, "plot_force_480x320.png");
}

TEST(PlotRender, SameInputGivesIdenticalBytesAcrossRenderers) {
  Image first, figure;
  {
    Renderer renderer(test::makeConfig(320, 240));
    first = renderer.render(overlayScene());
    figure = renderer.renderPlots({forcePanel(8, 8, 300, 200, plot::Theme::Light)}, {1, 1, 1});
    EXPECT_EQ(renderer.render(overlayScene()).rgba, first.rgba);
  }
  Renderer other(test::makeConfig(320, 240));
  EXPECT_EQ(other.render(overlayScene()).rgba, first.rgba);
  EXPECT_EQ(other.renderPlots({forcePanel(8, 8, 300, 200, plot::Theme::Light)}, {1, 1, 1}).rgba, figure.rgba);
}

TEST(PlotRender, DenseSeriesKeepsItsSpike) {
  // 20000 points in a 300 px panel are reduced per pixel column; a one-sample spike must survive.
  plot::Panel p;
  p.x_px = 10;
  p.y_px = 10;
  p.width_px = 300;
  p.height_px = 200;
  p.theme = plot::Theme::Light;
  p.y_min = 0;
  p.y_max = 10;
  plot::Series s;
  s.color_rgba = {1, 0, 0, 1};
  for (int i = 0; i < 20000; ++i) {
    s.x.push_back(static_cast<float>(i));
    s.y.push_back(i == 10001 ? 9.5f : 1.0f);
  }
  p.series = {s};
  Renderer renderer(test::makeConfig(320, 240));
  const Image& img = renderer.renderPlots({p}, {1, 1, 1});
  // Somewhere in the top part of the plot area there is a red pixel (the spike reaches y = 9.5 of 10).
  bool red_high = false;
  for (int y = 20; y < 90 && !red_high; ++y)
    for (int x = 10; x < 310; ++x) {
      const std::uint8_t* px = &img.rgba[(static_cast<std::size_t>(y) * 320 + x) * 4];
      if (px[0] > 200 && px[1] < 80 && px[2] < 80) {
        red_high = true;
        break;
      }
    }
  EXPECT_TRUE(red_high);
}

}  // namespace
}  // namespace ccsim::render

namespace ccsim::render {
namespace {

// The topmost row with a red pixel in columns [x0, x1) of `img`, or -1.
int topRed(const Image& img, int x0, int x1) {
  for (int y = 0; y < img.height; ++y)
    for (int x = x0; x < x1; ++x) {
      const std::uint8_t* px = &img.rgba[(static_cast<std::size_t>(y) * static_cast<std::size_t>(img.width) + static_cast<std::size_t>(x)) * 4];
      if (px[0] > 200 && px[1] < 120 && px[2] < 120) return y;
    }
  return -1;
}

// A one-sample spike is drawn to its value, not short of it: the figures are where a reader reads the peak force
// (ImGui's joins alone draw fig5b's 8.04 N touch to 6.9 N). Reference: the same value held over a plateau in a twin
// panel with the same axes. The plateau's top edge is half the 2 px line above the value and the spike's strokes end
// at it, so the tip must be within the line's width (2 px) of that edge; without the round turns it is 77 px short
// (row 166 for 89).
TEST(PlotRender, AOneSampleSpikeReachesItsValue) {
  auto panel = [](float x, int width_samples) {
    plot::Panel p;
    p.x_px = x;
    p.y_px = 10;
    p.width_px = 300;
    p.height_px = 400;
    p.theme = plot::Theme::Light;
    p.y_min = 0;
    p.y_max = 10;
    p.x_min = 0;
    p.x_max = 1400;
    plot::Series s;
    s.color_rgba = {1, 0, 0, 1};
    s.width_px = 2.0f;
    for (int i = 0; i <= 1400; ++i) {
      s.x.push_back(static_cast<float>(i));
      s.y.push_back(i >= 700 && i < 700 + width_samples ? 8.0f : 0.0f);
    }
    p.series = {s};
    return p;
  };
  Renderer renderer(test::makeConfig(640, 420));
  const Image& img = renderer.renderPlots({panel(10, 1), panel(330, 60)}, {1, 1, 1});
  const int spike = topRed(img, 10, 310), plateau = topRed(img, 330, 630);
  ASSERT_GT(plateau, 0);
  ASSERT_GT(spike, 0);
  EXPECT_LE(std::abs(spike - plateau), 2) << "spike tip at row " << spike << ", the value's row " << plateau;
}

}  // namespace
}  // namespace ccsim::render
