// Fig. 8's size and layout keys end to end (outputs.fig8): the smoke scenario (320 x 240 frames, three
// panels, no gripper) rendered with only fig8 on.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <utility>
#include <vector>
#include <string>

#include "ccsim/render/image_io.hpp"
#include "run_ccsim.hpp"
#include "test_support.hpp"

using ccsim::test::runCcsim;
using ccsim::test::sourcePath;
using ccsim::test::TempDir;
namespace fs = std::filesystem;

namespace {

const std::string kOnlyFig8 = " --set outputs.video=false --set outputs.plots=false --set outputs.snapshot_every_frames=0"
                              " --set outputs.log=false";

ccsim::render::Image fig8(const TempDir& dir, const std::string& name, const std::string& sets) {
  const fs::path out = dir.path() / name;
  const auto r = runCcsim("run '" + sourcePath("scenarios/tests/smoke.yaml") + "' --out '" + out.string() + "'" +
                          kOnlyFig8 + sets);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return ccsim::render::readPng((out / "fig8.png").string());
}

bool allWhite(const ccsim::render::Image& img, int x0, int y0, int w, int h) {
  for (int y = y0; y < y0 + h; ++y)
    for (int x = x0; x < x0 + w; ++x)
      for (int c = 0; c < 4; ++c)
        if (img.rgba[(static_cast<std::size_t>(y) * static_cast<std::size_t>(img.width) + static_cast<std::size_t>(x)) * 4 + static_cast<std::size_t>(c)] != 255)
          return false;
  return true;
}

}  // namespace

TEST(Fig8Cli, WidthColumnsTimesAndLabelsShapeTheFigure) {
  TempDir dir;
  // Default: one row of three 320 x 240 frames, 4 px gutters.
  const auto plain = fig8(dir, "plain", "");
  EXPECT_EQ(plain.width, 3 * 320 + 2 * 4);
  EXPECT_EQ(plain.height, 240);
  EXPECT_TRUE(allWhite(plain, 320, 0, 4, 240));  // the gutter

  // 640 px wide in two columns: panels (640 - 4) / 2 = 318 x 238 (the frames' 4:3, even), a 2 x 2 grid whose
  // fourth cell stays white.
  const auto grid = fig8(dir, "grid", " --set outputs.fig8.width_px=640 --set outputs.fig8.columns=2");
  EXPECT_EQ(grid.width, 640);
  EXPECT_EQ(grid.height, 2 * 238 + 4);
  EXPECT_TRUE(allWhite(grid, 318 + 4, 238 + 4, 318, 238));
  EXPECT_FALSE(allWhite(grid, 0, 238 + 4, 318, 238));  // the third panel is drawn

  // Two panels at given times, in one row at the frames' size.
  const auto two = fig8(dir, "two", " --set outputs.fig8.panel_times_s=[0.2,1.2]");
  EXPECT_EQ(two.width, 2 * 320 + 4);
  EXPECT_EQ(two.height, 240);

  // Labels change only the captions: the same figure otherwise, so most of it is equal.
  const auto labelled = fig8(dir, "labelled", " --set outputs.fig8.labels=[A,B,C]");
  ASSERT_EQ(labelled.width, plain.width);
  ASSERT_EQ(labelled.height, plain.height);
  std::size_t differ = 0;
  for (std::size_t i = 0; i < plain.rgba.size(); ++i) differ += plain.rgba[i] != labelled.rgba[i];
  EXPECT_GT(differ, 0u);
  EXPECT_LT(differ, plain.rgba.size() / 20) << "more than the captions changed";

  // A figure with fig8 off writes none.
  const fs::path off = dir.path() / "off";
  ASSERT_EQ(runCcsim("run '" + sourcePath("scenarios/tests/smoke.yaml") + "' --out '" + off.string() + "'" + kOnlyFig8 +
                     " --set outputs.fig8=false").exit_code, 0);
  EXPECT_FALSE(fs::exists(off / "fig8.png"));
}

// outputs.plot_format picks plots/'s files: png, svg, pdf, both (png and svg) or all three. A PDF starts as one.
TEST(PlotFormatCli, EachFormatWritesItsFilesOnly) {
  TempDir dir;
  for (const auto& [format, want] : std::vector<std::pair<std::string, std::vector<std::string>>>{
           {"pdf", {".pdf"}}, {"svg", {".svg"}}, {"both", {".png", ".svg"}}, {"all", {".pdf", ".png", ".svg"}}}) {
    const fs::path out = dir.path() / format;
    // plots/ is written by rendering runs: the frames at a small size keep it quick.
    const auto r = runCcsim("run '" + sourcePath("scenarios/tests/smoke.yaml") + "' --out '" + out.string() + "'" +
                            " --set outputs.video=false --set outputs.fig8=false --set outputs.snapshot_every_frames=0"
                            " --set outputs.log=false --set render.width=160 --set render.height=120"
                            " --set outputs.plot_format=" + format);
    ASSERT_EQ(r.exit_code, 0) << format << ": " << r.err;
    std::vector<std::string> got;
    for (const auto& e : fs::directory_iterator(out / "plots")) got.push_back(e.path().filename().string());
    std::sort(got.begin(), got.end());
    std::vector<std::string> expected;
    for (const char* name : {"errors", "force", "torques"})
      for (const auto& ext : want) expected.push_back(name + ext);
    std::sort(expected.begin(), expected.end());
    EXPECT_EQ(got, expected) << format;
    if (format == "pdf") {
      EXPECT_EQ(ccsim::test::readFile(out / "plots" / "force.pdf").rfind("%PDF-1.4", 0), 0u);
    }
  }
}
