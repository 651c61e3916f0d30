// A spatial run filmed again from its log.h5 (docs/outputs.md "log.h5", docs/render.md "Spatial films"): `ccsim render`
// of the run's own clock gives the run's snapshots, video and Fig. 8 byte for byte; the run's frames are at exactly
// k / fps; a slow-motion window is interpolated from the log and its first frame, a logged one, is the run's; `ccsim
// montage` films spatial runs side by side and overlaid, and refuses a planar run among them.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

#include "ccsim/json/json.hpp"
#include "ccsim/log/run_log.hpp"
#include "ccsim/plant/spatial.hpp"
#include "ccsim/replay/replay.hpp"
#include "ccsim/scenario/load.hpp"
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
// snapshot every frame, the video and Fig. 8, logged with every control tick, the arm's loop at 1 kHz (a tick every
// plant step, so the ticks are the states the frames are interpolated between); run once for every test here.
class SpatialReplay : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir;
    run_ = dir_->path() / "run";
    const auto r = runCcsim("run '" + sourcePath("scenarios/spatial/reach_7dof.yaml") +
                            "' --quiet --set simulation.duration_s=1 --set render.fps=3 --set render.width=320 "
                            "--set render.height=180 --set outputs.snapshot_every_frames=1 --set outputs.video=true "
                            "--set outputs.fig8.enabled=true --set outputs.log=true --set outputs.log_ticks=true "
                            "--set controller.manipulator_rate_hz=1000 --out '" + run_.string() + "'");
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

// Frame k is the state at k / fps interpolated between the two plant steps around it: bit for bit
// plant::interpolate of the two logged ticks that bracket it (the states before and after that step), at the
// fraction of the step k / fps is.
TEST_F(SpatialReplay, TheLogHoldsTheFramesAtExactlyKOverFps) {
  const log::RunLog log = log::readLog(run_ / "log.h5");
  EXPECT_TRUE(log.meta.spatial);
  EXPECT_FALSE(log.meta.has_target);
  EXPECT_EQ(log.meta.joints, 7u);
  EXPECT_EQ(log.meta.wheels, 4u);
  ASSERT_EQ(log.frames.size(), 3u);  // 0, 1/3, 2/3 s (1 s itself is past the last frame of a 1 s run)
  ASSERT_EQ(log.spatial_ticks.size(), 1000u);
  for (std::size_t k = 1; k < log.frames.size(); ++k) {
    SCOPED_TRACE(k);
    const auto& st = log.frames[k].spatial_state;
    const double t = static_cast<double>(k) / 3.0;
    EXPECT_NEAR(st.t_s, t, 1e-12);
    const auto after = std::upper_bound(log.spatial_ticks.begin(), log.spatial_ticks.end(), t,
                                        [](double v, const plant::SpatialPlantState& s) { return v < s.t_s; });
    ASSERT_TRUE(after != log.spatial_ticks.begin() && after != log.spatial_ticks.end());
    const plant::SpatialPlantState& a = *(after - 1);
    const plant::SpatialPlantState& b = *after;
    EXPECT_GT(t - a.t_s, 1e-6);  // between the steps, not on one
    const plant::SpatialPlantState want = plant::interpolate(a, b, (t - a.t_s) / (b.t_s - a.t_s));
    EXPECT_EQ(st.ee.position_m, want.ee.position_m);
    EXPECT_EQ(st.ee.orientation, want.ee.orientation);
    EXPECT_EQ(st.base.orientation, want.base.orientation);
    EXPECT_EQ(st.joint_angle_rad, want.joint_angle_rad);
    EXPECT_NE(st.ee.position_m, a.ee.position_m);
    EXPECT_NE(st.ee.position_m, b.ee.position_m);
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
                            " --set outputs.snapshot_every_frames=1 --set outputs.video=false --set outputs.plots=true --out '" +
                            m.string() + "'");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const json::Json summary = json::parse(readFile(m / "summary.json"));
    EXPECT_EQ(render(summary, "frames").asNumber(), 3);
    EXPECT_TRUE(fs::exists(m / "snapshots/frame_000002.png"));
    EXPECT_FALSE(fs::exists(m / "plots"));  // asked for: the planar telemetry's figures, not drawn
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

// A log whose sizes disagree with the scenario stored in it is refused naming the attribute
// (replay::checkLogMatchesScenario, what `render` and `montage` check before drawing): the run's own log against its
// scenario passes; with a target or slosh it does not have, another joint count, or as a planar log, it is refused.
// (Edited in the file itself the reader refuses such a log first: its datasets no longer match its attributes.)
TEST_F(SpatialReplay, ALogThatDisagreesWithItsScenarioIsRefused) {
  const log::RunLog run = log::readLog(run_ / "log.h5");
  const scenario::Scenario s =
      scenario::loadScenarioText(run.meta.scenario_text, "scenario", run.meta.source_path).scenario;
  EXPECT_NO_THROW(replay::checkLogMatchesScenario(run, s, run_ / "log.h5"));
  auto refused = [&](void (*edit)(log::RunLog&), const std::string& why) {
    log::RunLog edited = run;
    edit(edited);
    try {
      replay::checkLogMatchesScenario(edited, s, run_ / "log.h5");
      ADD_FAILURE() << "accepted: " << why;
    } catch (const log::LogError& e) {
      EXPECT_NE(std::string(e.what()).find(why), std::string::npos) << e.what();
    }
  };
  refused([](log::RunLog& l) { l.meta.has_target = true; }, "its target attribute is 1 where its scenario has 0");
  refused([](log::RunLog& l) { l.meta.has_slosh = true; }, "its slosh attribute is 1 where its scenario has 0");
  refused([](log::RunLog& l) { l.meta.joints = 6; }, "its joints attribute is 6 where its scenario has 7");
  refused([](log::RunLog& l) { l.meta.spatial = false; }, "a planar log whose scenario is spatial");
}

}  // namespace
}  // namespace ccsim::test
