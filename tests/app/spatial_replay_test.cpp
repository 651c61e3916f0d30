// A spatial run filmed again from its log.h5 (docs/outputs.md "log.h5", docs/render.md "Spatial films"): `ccsim render`
// of the run's own clock gives the run's snapshots, video and Fig. 8 byte for byte; the run's frames are at exactly
// k / fps; a slow-motion window is interpolated from the log and its first frame, a logged one, is the run's; `ccsim
// montage` films spatial runs side by side and overlaid, and refuses a planar run among them.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "ccsim/json/json.hpp"
#include "ccsim/log/run_log.hpp"
#include "run_ccsim.hpp"

namespace ccsim::test {
namespace {

namespace fs = std::filesystem;

// summary.json's render.<key> (a failed lookup fails the test rather than crashing it).
const json::Json& render(const json::Json& summary, const char* key) {
  static const json::Json null;
  const json::Json* section = summary.find("render");
  const json::Json* value = section ? section->find(key) : nullptr;
  EXPECT_NE(value, nullptr) << "render." << key;
  return value ? *value : null;
}

// reach_7dof for 1 s at 3 frames per second (frames between the 1 ms steps: 1/3 s is no step's time), 320 × 180, a
// snapshot every frame, the video and Fig. 8, logged; run once for every test here.
class SpatialReplay : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir;
    run_ = dir_->path() / "run";
    const auto r = runCcsim("run '" + sourcePath("scenarios/spatial/reach_7dof.yaml") +
                            "' --quiet --set simulation.duration_s=1 --set render.fps=3 --set render.width=320 "
                            "--set render.height=180 --set outputs.snapshot_every_frames=1 --set outputs.video=true "
                            "--set outputs.fig8.enabled=true --set outputs.log=true --out '" + run_.string() + "'");
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  static void TearDownTestSuite() {
    delete dir_;
    dir_ = nullptr;
  }
  static TempDir* dir_;
  static fs::path run_;
};
TempDir* SpatialReplay::dir_ = nullptr;
fs::path SpatialReplay::run_;

TEST_F(SpatialReplay, TheLogHoldsTheFramesAtExactlyKOverFps) {
  const log::RunLog log = log::readLog(run_ / "log.h5");
  EXPECT_TRUE(log.meta.spatial);
  EXPECT_FALSE(log.meta.has_target);
  EXPECT_EQ(log.meta.joints, 7u);
  EXPECT_EQ(log.meta.wheels, 4u);
  ASSERT_EQ(log.frames.size(), 3u);  // 0, 1/3, 2/3 s (1 s itself is past the last frame of a 1 s run)
  for (std::size_t k = 0; k < log.frames.size(); ++k) {
    const auto& st = log.frames[k].spatial_state;
    // The time interpolated between two 1 ms steps: k / 3 to rounding (the step's clock sums 1e-3 each step).
    EXPECT_NEAR(st.t_s, static_cast<double>(k) / 3.0, 1e-12) << k;
    double n = 0;
    for (double c : st.ee.orientation) n += c * c;
    EXPECT_NEAR(n, 1.0, 1e-12) << k;  // slerp keeps the quaternion unit
    EXPECT_EQ(st.link.size(), 7u);
  }
}

TEST_F(SpatialReplay, ARenderOnTheRunsClockIsTheRunsFilmByteForByte) {
  const fs::path again = dir_->path() / "again";
  const auto r = runCcsim("render '" + run_.string() + "' --quiet --out '" + again.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* f : {"snapshots/frame_000000.png", "snapshots/frame_000001.png", "snapshots/frame_000002.png",
                        "video.mp4", "fig8.png"}) {
    ASSERT_TRUE(fs::exists(run_ / f)) << f;
    EXPECT_EQ(readFile(run_ / f), readFile(again / f)) << f;
  }
  const json::Json summary = json::parse(readFile(again / "summary.json"));
  EXPECT_FALSE(render(summary, "interpolated").asBool());
  EXPECT_EQ(render(summary, "frames").asNumber(), 3);
}

// At a quarter speed from 1/3 s, 0.2 s of the run: 1 + floor(0.2 / (0.25 / 3)) = 3 frames, two of them between the
// logged frames (interpolated). The first is the run's logged frame 1: the same picture as the run's snapshot.
TEST_F(SpatialReplay, ASlowMotionWindowIsInterpolatedFromTheLog) {
  const fs::path slow = dir_->path() / "slow";
  const auto r = runCcsim("render '" + run_.string() + "' --quiet --speed 0.25 --from 0.3333333333333333 --to 0.5333 "
                          "--set outputs.video=false --out '" + slow.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json::Json summary = json::parse(readFile(slow / "summary.json"));
  EXPECT_TRUE(render(summary, "interpolated").asBool());
  EXPECT_EQ(render(summary, "frames").asNumber(), 3);
  EXPECT_EQ(readFile(slow / "snapshots/frame_000000.png"), readFile(run_ / "snapshots/frame_000001.png"));
  EXPECT_NE(readFile(slow / "snapshots/frame_000001.png"), readFile(slow / "snapshots/frame_000000.png"));
  EXPECT_FALSE(fs::exists(slow / "fig8.png"));  // Fig. 8 is of the whole run at its own clock
}

TEST_F(SpatialReplay, AMontageFilmsSpatialRunsAndRefusesAPlanarOneAmongThem) {
  // A second run: the EE's goal 10 cm lower.
  const fs::path other = dir_->path() / "other";
  ASSERT_EQ(runCcsim("run '" + (run_ / "scenario.yaml").string() +
                     "' --quiet --set trajectory.ee_goal_xyz_m=[3.224,0.473,2.606] --out '" + other.string() + "'")
                .exit_code,
            0);
  for (const char* layout : {"1x2", "overlay"}) {
    SCOPED_TRACE(layout);
    const fs::path m = dir_->path() / (std::string("montage_") + layout);
    const auto r = runCcsim("montage '" + run_.string() + "' '" + other.string() + "' --quiet --layout " + layout +
                            " --set outputs.snapshot_every_frames=1 --set outputs.video=false --out '" + m.string() + "'");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const json::Json summary = json::parse(readFile(m / "summary.json"));
    EXPECT_EQ(render(summary, "frames").asNumber(), 3);
    EXPECT_TRUE(fs::exists(m / "snapshots/frame_000002.png"));
    EXPECT_FALSE(fs::exists(m / "plots"));
  }
  const fs::path planar = dir_->path() / "planar";
  ASSERT_EQ(runCcsim("run '" + sourcePath("scenarios/tests/smoke.yaml") +
                     "' --quiet --no-render --set simulation.duration_s=0.5 --out '" + planar.string() + "'")
                .exit_code,
            0);
  const fs::path mixed = dir_->path() / "mixed";
  const auto r = runCcsim("montage '" + run_.string() + "' '" + planar.string() + "' --out '" + mixed.string() + "'");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("a montage's runs are all planar or all spatial"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(mixed));
}

}  // namespace
}  // namespace ccsim::test
