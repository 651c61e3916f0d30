// End to end: `ccsim run` on a short scenario exercises every library and writes every output.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>

#include "ccsim/render/image_io.hpp"
#include "run_ccsim.hpp"
#include "test_support.hpp"

using ccsim::test::readFile;
using ccsim::test::runCcsim;
using ccsim::test::sourcePath;
using ccsim::test::TempDir;
namespace fs = std::filesystem;

namespace {

// summary.json without its timing lines (wall time differs run to run).
std::string withoutTiming(const std::string& json) {
  std::istringstream in(json);
  std::string line, out;
  while (std::getline(in, line))
    if (line.find("wall_s") == std::string::npos && line.find("real_time_factor") == std::string::npos)
      out += line + "\n";
  return out;
}

class Smoke : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir();
    const std::string scenario = "'" + sourcePath("scenarios/tests/smoke.yaml") + "'";
    first_ = runCcsim("run " + scenario + " --quiet --out '" + (dir_->path() / "a").string() + "'");
    second_ = runCcsim("run " + scenario + " --quiet --out '" + (dir_->path() / "b").string() + "'");
    norender_ = runCcsim("run " + scenario + " --quiet --no-render --out '" + (dir_->path() / "c").string() + "'");
  }
  static void TearDownTestSuite() { delete dir_; }
  static fs::path out(const char* which) { return dir_->path() / which; }
  static inline TempDir* dir_ = nullptr;
  static inline ccsim::test::Result first_, second_, norender_;
};

}  // namespace

TEST_F(Smoke, RunSucceedsAndWritesEveryOutput) {
  ASSERT_EQ(first_.exit_code, 0) << first_.err;
  for (const char* f : {"scenario.yaml", "telemetry.csv", "summary.json", "video.mp4", "snapshots/frame_000000.png",
                        "snapshots/frame_000005.png", "snapshots/frame_000010.png"})
    EXPECT_TRUE(fs::is_regular_file(out("a") / f)) << f;
  EXPECT_FALSE(fs::exists(out("a") / "snapshots/frame_000015.png"));  // 1.5 s at 10 fps: frames 0..14
}

TEST_F(Smoke, TelemetryHasUnitsInTheHeaderAndOneRowPerLoggedTick) {
  ASSERT_EQ(first_.exit_code, 0) << first_.err;
  std::istringstream csv(readFile(out("a") / "telemetry.csv"));
  std::string header, line;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("t_s,phase,base_x_m,base_y_m,base_angle_deg,attitude_error_deg", 0), 0u) << header;
  for (const char* col : {"ee_x_m", "q1_deg", "q3_desired_deg", "tau2_Nm", "tau_rw1_Nm", "contact_force_N",
                          "momentum_x_Ns", "momentum_y_Ns", "angular_momentum_z_Nms"})
    EXPECT_NE(header.find(col), std::string::npos) << col;
  int rows = 0;
  while (std::getline(csv, line)) ++rows;
  EXPECT_EQ(rows, 150);  // 1.5 s at 1 kHz, every 10th tick
}

TEST_F(Smoke, EffectiveScenarioIsWrittenAndValid) {
  ASSERT_EQ(first_.exit_code, 0) << first_.err;
  const auto r = runCcsim("validate '" + (out("a") / "scenario.yaml").string() + "'");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const std::string eff = readFile(out("a") / "scenario.yaml");
  EXPECT_EQ(eff.find("\nextends:"), std::string::npos);
  EXPECT_NE(eff.find("mass_kg: 19.7"), std::string::npos);
}

TEST_F(Smoke, SnapshotIsARealPicture) {
  ASSERT_EQ(first_.exit_code, 0) << first_.err;
  const auto img = ccsim::render::readPng((out("a") / "snapshots/frame_000005.png").string());
  ASSERT_EQ(img.width, 320);
  ASSERT_EQ(img.height, 240);
  std::set<std::uint32_t> colours;
  for (std::size_t i = 0; i + 3 < img.rgba.size(); i += 4)
    colours.insert(static_cast<std::uint32_t>(img.rgba[i]) << 16 | static_cast<std::uint32_t>(img.rgba[i + 1]) << 8 |
                   img.rgba[i + 2]);
  EXPECT_GT(colours.size(), 50u) << "a lit scene with an overlay has many distinct colours";
  // Opaque: no pass fixes alpha up, the blending keeps it at 1 (engine/render/src/renderer.cpp, read()).
  for (std::size_t i = 3; i < img.rgba.size(); i += 4) ASSERT_EQ(img.rgba[i], 255) << "alpha of pixel " << i / 4;
}

TEST_F(Smoke, VideoHasTheExpectedFramesAndDuration) {
  ASSERT_EQ(first_.exit_code, 0) << first_.err;
  const auto probe = ccsim::render::probeVideo((out("a") / "video.mp4").string());
  EXPECT_EQ(probe.codec, "h264");
  EXPECT_EQ(probe.width, 320);
  EXPECT_EQ(probe.height, 240);
  EXPECT_EQ(probe.frames, 15);
  EXPECT_NEAR(probe.duration_s, 1.5, 1e-3);  // container duration in ms ticks at most
  EXPECT_EQ(probe.color_primaries, "bt709");
}

TEST_F(Smoke, SameScenarioTwiceGivesIdenticalBytes) {
  ASSERT_EQ(first_.exit_code, 0) << first_.err;
  ASSERT_EQ(second_.exit_code, 0) << second_.err;
  EXPECT_EQ(readFile(out("a") / "telemetry.csv"), readFile(out("b") / "telemetry.csv"));
  EXPECT_EQ(withoutTiming(readFile(out("a") / "summary.json")), withoutTiming(readFile(out("b") / "summary.json")));
  EXPECT_EQ(readFile(out("a") / "snapshots/frame_000010.png"), readFile(out("b") / "snapshots/frame_000010.png"));
  EXPECT_EQ(readFile(out("a") / "video.mp4"), readFile(out("b") / "video.mp4"));
}

TEST_F(Smoke, WritesFig8AndPlotsDeterministically) {
  ASSERT_EQ(first_.exit_code, 0) << first_.err;
  const auto fig8 = ccsim::render::readPng((out("a") / "fig8.png").string());
  EXPECT_GT(fig8.width, 3 * 320);  // three 320x240 panels and two gutters
  EXPECT_EQ(fig8.height, 240);
  for (std::size_t i = 3; i < fig8.rgba.size(); i += 4) ASSERT_EQ(fig8.rgba[i], 255) << "fig8 alpha, pixel " << i / 4;
  const auto plot = ccsim::render::readPng((out("a") / "plots/force.png").string());
  for (std::size_t i = 3; i < plot.rgba.size(); i += 4) ASSERT_EQ(plot.rgba[i], 255) << "plot alpha, pixel " << i / 4;
  for (const char* f : {"plots/force.png", "plots/errors.png", "plots/torques.png"}) {
    ASSERT_TRUE(fs::is_regular_file(out("a") / f)) << f;
    EXPECT_EQ(readFile(out("a") / f), readFile(out("b") / f)) << f;
  }
  EXPECT_EQ(readFile(out("a") / "fig8.png"), readFile(out("b") / "fig8.png"));
  EXPECT_FALSE(fs::exists(out("c") / "fig8.png"));
  EXPECT_FALSE(fs::exists(out("c") / "plots"));
}

TEST_F(Smoke, FirstVideoFrameIsCloseToTheFirstSnapshot) {
  ASSERT_EQ(first_.exit_code, 0) << first_.err;
  const auto video = ccsim::render::decodeFirstFrame((out("a") / "video.mp4").string());
  const auto png = ccsim::render::readPng((out("a") / "snapshots/frame_000000.png").string());
  ASSERT_EQ(video.width, png.width);
  ASSERT_EQ(video.height, png.height);
  double se = 0;
  long n = 0;
  for (std::size_t i = 0; i < png.rgba.size(); i += 4)
    for (std::size_t c = 0; c < 3; ++c, ++n) {
      const double d = double(video.rgba[i + c]) - double(png.rgba[i + c]);
      se += d * d;
    }
  const double psnr_db = 10.0 * std::log10(255.0 * 255.0 / std::max(se / double(n), 1e-12));
  EXPECT_GT(psnr_db, 28.0) << "H.264 at crf 20 is lossy (~36 dB) but must show the same picture";
}

TEST_F(Smoke, RenderingDoesNotChangeThePhysics) {
  ASSERT_EQ(norender_.exit_code, 0) << norender_.err;
  EXPECT_FALSE(fs::exists(out("c") / "video.mp4"));
  EXPECT_FALSE(fs::exists(out("c") / "snapshots"));
  EXPECT_EQ(readFile(out("a") / "telemetry.csv"), readFile(out("c") / "telemetry.csv"));
}
