// Fig. 8's layout keys (outputs.fig8): the geometry and captions the module draws, from the scenario.
#include <gtest/gtest.h>

#include "ccsim/scenario/load.hpp"
#include "ccsim/scene/fig8_layout.hpp"

namespace ccsim::sim {
using scene::Fig8Layout;
using scene::fig8Label;
using scene::fig8Layout;
namespace {

scenario::Scenario smoke(const std::vector<std::string>& sets = {}) {
  std::vector<scenario::Override> o;
  for (const auto& s : sets) o.push_back(scenario::Override{s});
  return scenario::loadScenario(std::string(CCSIM_SOURCE_DIR) + "/scenarios/tests/smoke.yaml", o).scenario;
}

// The defaults are the figure of earlier versions: one row of frames at render size, max(4, width / 160) gutters.
TEST(Fig8Layout, DefaultsAreOneRowOfFramesAtRenderSize) {
  scenario::Scenario s = smoke({"render.width=1280", "render.height=720"});
  const Fig8Layout l = fig8Layout(s, 3);
  EXPECT_EQ(l.cols, 3);
  EXPECT_EQ(l.rows, 1);
  EXPECT_EQ(l.panel_w, 1280);
  EXPECT_EQ(l.panel_h, 720);
  EXPECT_EQ(l.gap, 8);
  EXPECT_EQ(l.width, 3 * 1280 + 2 * 8);
  EXPECT_EQ(l.height, 720);
  EXPECT_EQ(l.x(2), 2 * (1280 + 8));
  EXPECT_FALSE(l.own_renderer);
  EXPECT_EQ(fig8Layout(smoke({"render.width=320", "render.height=240"}), 4).gap, 4);  // at least 4 px
}

// A column-wide figure: width_px fixes the whole width; the panels keep the frames' aspect ratio, even sizes, and the
// captions are width / 36 px (7 pt when the figure is printed 3.5 in = 252 pt wide: 252 / 36 = 7).
TEST(Fig8Layout, WidthFixesTheFigureAndTheCaptionSize) {
  scenario::Scenario s = smoke({"render.width=1280", "render.height=720", "outputs.fig8.width_px=1050"});
  const Fig8Layout l = fig8Layout(s, 3);
  EXPECT_EQ(l.width, 1050);
  EXPECT_EQ(l.gap, 4);                    // max(4, 1050 / 480)
  EXPECT_EQ(l.panel_w, 346);              // (1050 - 2 * 4) / 3 = 347.3, even
  EXPECT_EQ(l.panel_h, 194);              // 346 * 720 / 1280 = 194.6, to the nearest even
  EXPECT_EQ(l.x0, (1050 - (3 * 346 + 2 * 4)) / 2);
  EXPECT_LE(l.x(2) + l.panel_w, l.width);
  EXPECT_EQ(l.height, 194);
  EXPECT_FLOAT_EQ(l.font_px, 29.0f);      // round(1050 / 36)
  EXPECT_TRUE(l.own_renderer);
}

TEST(Fig8Layout, ColumnsMakeAGrid) {
  scenario::Scenario s = smoke({"render.width=640", "render.height=480", "outputs.fig8.columns=2"});
  const Fig8Layout l = fig8Layout(s, 4);
  EXPECT_EQ(l.cols, 2);
  EXPECT_EQ(l.rows, 2);
  EXPECT_EQ(l.width, 2 * 640 + 4);
  EXPECT_EQ(l.height, 2 * 480 + 4);
  EXPECT_EQ(l.x(3), 644);
  EXPECT_EQ(l.y(3), 484);
  EXPECT_EQ(fig8Layout(s, 3).rows, 2);   // three panels in two columns: the fourth cell stays white
  EXPECT_EQ(fig8Layout(smoke({"outputs.fig8.columns=6"}), 3).cols, 3);  // never more columns than panels
  EXPECT_FLOAT_EQ(fig8Layout(smoke({"outputs.fig8.font_px=40"}), 3).font_px, 40.0f);
  EXPECT_TRUE(fig8Layout(smoke({"outputs.fig8.font_px=40"}), 3).own_renderer);
}

TEST(Fig8Layout, CaptionsAreTheLabelsOrThePapers) {
  const scenario::Scenario plain = smoke();
  EXPECT_EQ(fig8Label(plain, 0, false), "(a) initial position");
  EXPECT_EQ(fig8Label(plain, 2, false), "(c) contact");
  EXPECT_EQ(fig8Label(plain, 2, true), "(c) no contact");
  EXPECT_EQ(fig8Label(plain, 3, false), "(d) captured");
  const scenario::Scenario mine = smoke({"outputs.fig8.labels=[start, 'mid, free', end]"});
  EXPECT_EQ(fig8Label(mine, 1, false), "mid, free");
  EXPECT_EQ(fig8Label(mine, 2, true), "end");  // a label given is the label, contact or not
}

// `fig8: false` (the earlier bool, and --set outputs.fig8=false) is `fig8: {enabled: false}`.
TEST(Fig8Layout, ABoolStandsForEnabled) {
  EXPECT_TRUE(smoke().outputs.fig8.enabled);
  EXPECT_FALSE(smoke({"outputs.fig8=false"}).outputs.fig8.enabled);
  EXPECT_FALSE(smoke({"outputs.fig8.enabled=false"}).outputs.fig8.enabled);
  EXPECT_EQ(smoke({"outputs.fig8=false"}).outputs.fig8.width_px, 0);  // the section's defaults still filled in
}

}  // namespace
}  // namespace ccsim::sim
