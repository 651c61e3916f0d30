// `ccsim render` end to end (docs/outputs.md "Re-rendering a run"): the run's own outputs again byte for byte, also
// from a --no-render run's log; a window; slow motion; the refusals.
#include <gtest/gtest.h>

#include <utility>
#include <hdf5.h>

#include <filesystem>
#include <fstream>
#include <regex>

#include "ccsim/render/image_io.hpp"
#include "run_ccsim.hpp"
#include "test_support.hpp"

namespace ccsim::test {
namespace {
namespace fs = std::filesystem;

// The smoke scenario (1.5 s at 10 fps: 15 frames, snapshots every 5, video, fig8, plots), rendered and not.
class Render : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir();
    const auto scenario = sourcePath("scenarios/tests/smoke.yaml");
    ASSERT_EQ(runCcsim("run " + scenario + " --quiet --out " + (dir_->path() / "run").string()).exit_code, 0);
    ASSERT_EQ(runCcsim("run " + scenario + " --quiet --no-render --out " + (dir_->path() / "bare").string()).exit_code, 0);
    ASSERT_EQ(runCcsim("run " + scenario + " --quiet --no-render --set simulation.duration_s=1 --set trajectory.duration_s=1 --out " +
                       (dir_->path() / "short").string())
                  .exit_code,
              0);
  }
  static void TearDownTestSuite() {
    delete dir_;
    dir_ = nullptr;
  }
  static fs::path path(const std::string& name) { return dir_->path() / name; }
  static TempDir* dir_;
};
TempDir* Render::dir_ = nullptr;

// Every file the frames wrote (snapshots, video, fig8, plots), relative to the run directory.
std::vector<fs::path> filmed(const fs::path& run) {
  std::vector<fs::path> out;
  for (const auto& e : fs::recursive_directory_iterator(run)) {
    if (!e.is_regular_file()) continue;
    const auto rel = fs::relative(e.path(), run);
    const auto name = rel.string();
    if (name == "scenario.yaml" || name == "summary.json" || name == "telemetry.csv" || name == "log.h5") continue;
    out.push_back(rel);
  }
  std::sort(out.begin(), out.end());
  return out;
}

void expectSameFilm(const fs::path& expected, const fs::path& actual) {
  const auto files = filmed(expected);
  ASSERT_GE(files.size(), 7u);  // 3 snapshots, the video, fig8 and three plots
  EXPECT_EQ(files, filmed(actual));
  for (const auto& f : files) EXPECT_TRUE(readFile(expected / f) == readFile(actual / f)) << f;
}

TEST_F(Render, WithTheRunsSettingsItIsTheRunsFilmByteForByte) {
  const auto r = runCcsim("render " + path("run").string() + " --quiet --out " + path("again").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expectSameFilm(path("run"), path("again"));
  EXPECT_NE(readFile(path("again") / "summary.json").find("\"frames\": 15"), std::string::npos);
}

TEST_F(Render, ARunWithoutFramesCanBeFilmedLater) {
  EXPECT_FALSE(fs::exists(path("bare") / "video.mp4"));
  const auto r = runCcsim("render " + path("bare").string() + " --quiet --out " + path("later").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expectSameFilm(path("run"), path("later"));
}

TEST_F(Render, AWindowIsTheSameFramesAsTheWholeRun) {
  const auto r = runCcsim("render " + path("run").string() + " --quiet --from 0.5 --to 1.0 --set outputs.snapshot_every_frames=1 --out " +
                          path("window").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // Frames 5..10 of the run, named by the run's frame index: the run wrote frames 5 and 10, the window's files of them
  // are the same bytes; nothing outside the window.
  EXPECT_TRUE(readFile(path("window") / "snapshots/frame_000005.png") == readFile(path("run") / "snapshots/frame_000005.png"));
  EXPECT_TRUE(readFile(path("window") / "snapshots/frame_000010.png") == readFile(path("run") / "snapshots/frame_000010.png"));
  for (int k = 5; k <= 10; ++k) {
    char name[32];
    std::snprintf(name, sizeof name, "snapshots/frame_%06d.png", k);
    EXPECT_TRUE(fs::exists(path("window") / name)) << name;
  }
  EXPECT_FALSE(fs::exists(path("window") / "snapshots/frame_000000.png"));
  EXPECT_FALSE(fs::exists(path("window") / "snapshots/frame_000011.png"));
  // A window between two run frames (10 fps: 0.55 s) has no run frames: numbered from 0.
  const auto between = runCcsim("render " + path("run").string() + " --quiet --from 0.55 --to 1.0 --set "
                                "outputs.snapshot_every_frames=1 --set outputs.video=false --out " + path("between").string());
  ASSERT_EQ(between.exit_code, 0) << between.err;
  EXPECT_TRUE(fs::exists(path("between") / "snapshots/frame_000000.png"));
  EXPECT_FALSE(fs::exists(path("window") / "fig8.png"));  // of the whole run only
}

TEST_F(Render, SlowMotionHasFourTimesTheFrames) {
  const auto r = runCcsim("render " + path("run").string() + " --from 0.5 --to 1.0 --speed 0.25 --set "
                          "outputs.snapshot_every_frames=10 --set outputs.snapshot_names=time --out " + path("slow").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string summary = readFile(path("slow") / "summary.json");
  // 0.5 s of run time at 10 fps, 0.25 run seconds a second: 20 frame steps, 21 frames.
  EXPECT_NE(summary.find("\"frames\": 21"), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"interpolated\": true"), std::string::npos) << summary;
  EXPECT_TRUE(fs::exists(path("slow") / "video.mp4"));
  EXPECT_NE(r.err.find("21 frames, some interpolated"), std::string::npos) << r.err;
  // Snapshots named by their run time: every 10th film frame is every 0.25 run seconds.
  for (const char* f : {"t_000.500s.png", "t_000.750s.png", "t_001.000s.png"})
    EXPECT_TRUE(fs::exists(path("slow") / "snapshots" / f)) << f;
}

TEST_F(Render, KeysThatChangeTheRunAreRefused) {
  for (const std::string key : {"controller.contact.f_d=2", "simulation.step_s=0.002", "outputs.telemetry_every_ticks=1",
                                "system.target.mass_kg=3"}) {
    const auto out = path("refused");
    const auto r = runCcsim("render " + path("run").string() + " --set " + key + " --out " + out.string());
    EXPECT_EQ(r.exit_code, 2) << key;
    EXPECT_NE(r.err.find(key.substr(0, key.find('='))), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out));
  }
  // A bad value of a key it may change: the scenario's own message, exit 3.
  const auto r = runCcsim("render " + path("run").string() + " --set render.width=7 --out " + path("refused").string());
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.err.find("render.width"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(path("refused")));
}

TEST_F(Render, AnUnreadableLogIsRefused) {
  EXPECT_EQ(runCcsim("render " + path("nothing").string()).exit_code, 3);
  const fs::path cut = path("cut");
  fs::create_directories(cut);
  const std::string bytes = readFile(path("run") / "log.h5");
  std::ofstream(cut / "log.h5", std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  const auto r = runCcsim("render " + cut.string() + " --out " + path("cut-out").string());
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.err.find("log.h5"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(path("cut-out")));
  EXPECT_EQ(runCcsim("render").exit_code, 2);
  EXPECT_EQ(runCcsim("render " + path("run").string() + " --speed 0").exit_code, 2);
}

// A log on which libhdf5 itself crashes (SIGFPE inside H5Dopen2: log_fuzz's reproducer) is refused like any damaged
// log, exit 3 naming the signal; without the reader process `render` died with it (exit 136). Montage reads alike.
TEST_F(Render, ALogThatCrashesLibhdf5IsRefused) {
  const fs::path crafted = path("crafted");
  fs::create_directories(crafted);
  fs::copy_file(std::string(CCSIM_SOURCE_DIR) + "/tests/fuzz/corpus/log/hdf5-open-sigfpe.h5", crafted / "log.h5");
  const auto r = runCcsim("render " + crafted.string() + " --out " + path("crafted-out").string());
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.err.find("the log reader was killed by signal 8"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(path("crafted-out")));
  const auto m = runCcsim("montage " + path("run").string() + " " + crafted.string() + " --out " +
                          path("crafted-montage").string());
  EXPECT_EQ(m.exit_code, 3) << m.err;
  EXPECT_FALSE(fs::exists(path("crafted-montage")));
}

// Two runs side by side on one clock: the longer run's 15 frames, the shorter (1 s: 10 frames) holding its last one;
// the figures with one curve a run.
TEST_F(Render, AMontageFilmsRunsSideBySideOnOneClock) {
  const auto out = path("montage");
  const auto r = runCcsim("montage " + path("run").string() + " " + path("short").string() +
                          " --labels long,short --set outputs.snapshot_every_frames=14 --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string summary = readFile(out / "summary.json");
  EXPECT_NE(summary.find("\"frames\": 15"), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"layout\": \"2x1\""), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"runs\": \"long, short\""), std::string::npos) << summary;
  for (const char* f : {"video.mp4", "plots/force.png", "plots/errors.png", "snapshots/frame_000000.png",
                        "snapshots/frame_000014.png"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  // The same runs the other way round: another film.
  ASSERT_EQ(runCcsim("montage " + path("short").string() + " " + path("run").string() + " --quiet --set "
                     "outputs.snapshot_every_frames=14 --out " + path("montage-swapped").string())
                .exit_code,
            0);
  EXPECT_FALSE(readFile(out / "snapshots/frame_000014.png") == readFile(path("montage-swapped") / "snapshots/frame_000014.png"));
  // Overlaid: one picture of the film's size, the second run ghosted over the first: not the first run's own frame.
  const auto ov = path("montage-overlay");
  ASSERT_EQ(runCcsim("montage " + path("run").string() + " " + path("short").string() + " --quiet --layout overlay --set "
                     "outputs.snapshot_every_frames=5 --out " + ov.string())
                .exit_code,
            0);
  EXPECT_NE(readFile(ov / "summary.json").find("\"layout\": \"overlay\""), std::string::npos);
  const auto a = render::readPng((ov / "snapshots/frame_000005.png").string());
  const auto own = render::readPng((path("run") / "snapshots/frame_000005.png").string());
  EXPECT_EQ(a.width, own.width);
  EXPECT_EQ(a.height, own.height);
  EXPECT_FALSE(a.rgba == own.rgba);
  // Refused: one run, a layout with too few tiles, a key that changes a run, a missing log.
  EXPECT_EQ(runCcsim("montage " + path("run").string()).exit_code, 2);
  EXPECT_EQ(runCcsim("montage " + path("run").string() + " " + path("short").string() + " --layout 1x1 --out " +
                     path("refused").string()).exit_code, 2);
  EXPECT_EQ(runCcsim("montage " + path("run").string() + " " + path("short").string() +
                     " --set controller.law=ccc --out " + path("refused").string()).exit_code, 2);
  EXPECT_EQ(runCcsim("montage " + path("run").string() + " " + path("nothing").string() + " --out " +
                     path("refused").string()).exit_code, 3);
  EXPECT_FALSE(fs::exists(path("refused")));
}

// render.theme: publication: a light table and page instead of the presentation's grey table on a dark background
// (the frame's bottom-right corner, on the lit table away from bodies and captions: 0.90 reflectance against 0.50).
// No re-render or montage replaces, or writes into, the run it films: --out RUN --force (and a directory inside RUN,
// and one holding it) is refused with exit 4, and the run's log and outputs are untouched.
TEST_F(Render, NeitherRenderNorMontageReplacesItsInput) {
  TempDir copy;
  const fs::path run = copy.path() / "run";
  fs::copy(path("run"), run, fs::copy_options::recursive);
  const std::string log = readFile(run / "log.h5"), summary = readFile(run / "summary.json");
  for (const fs::path& out : {run, run / "inside", copy.path()}) {
    const auto r = runCcsim("render '" + run.string() + "' --force --quiet --out '" + out.string() + "'");
    EXPECT_EQ(r.exit_code, 4) << out << r.err;
    if (out != copy.path()) {  // copy.path() is refused before: it is no run's output
      EXPECT_NE(r.err.find("input"), std::string::npos) << r.err;
    }
    const auto m = runCcsim("montage '" + run.string() + "' '" + path("run").string() + "' --force --quiet --out '" +
                            out.string() + "'");
    EXPECT_EQ(m.exit_code, 4) << out << m.err;
  }
  EXPECT_TRUE(readFile(run / "log.h5") == log);
  EXPECT_EQ(readFile(run / "summary.json"), summary);
  EXPECT_FALSE(fs::exists(run / "inside"));
}

// The film's frame count is checked before anything is drawn: --speed 1e-300 asked for 2^63 frames (and wrapped to a
// negative count, exit 0), 1e-9 for 1.4e10. Both are a bad command line (exit 2) that names the limit, with nothing
// written; --from far past the run names its time in a few digits.
TEST_F(Render, AFilmOfMoreFramesThanTheLimitIsRefusedBeforeDrawing) {
  TempDir out;
  for (const char* speed : {"1e-300", "1e-9"}) {
    const auto r = runCcsim("render '" + path("run").string() + "' --quiet --speed " + speed + " --out '" +
                            (out.path() / "film").string() + "'");
    EXPECT_EQ(r.exit_code, 2) << speed << r.err;
    EXPECT_NE(r.err.find("at most 1000000"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out.path() / "film"));
  }
  const auto far = runCcsim("render '" + path("run").string() + "' --quiet --from 1e308 --out '" +
                            (out.path() / "film").string() + "'");
  EXPECT_EQ(far.exit_code, 2) << far.err;
  EXPECT_LT(far.err.size(), 200u) << far.err;
}

// A log whose joints or wheels attribute disagrees with the scenario stored in it: `render` and `montage` died with
// SIGSEGV building the scene (joints = 0), or, with the datasets trimmed to match, drew an arm with a link missing.
// Both refuse it as a damaged log, exit 3, and leave no output (the reader's shape check catches the untrimmed 2 and 3;
// the check against the scenario catches 0, which has no columns to disagree with).
TEST_F(Render, ALogWhoseSizesDisagreeWithItsScenarioIsRefused) {
  for (const auto& [attribute, value] : {std::pair{"joints", 0LL}, std::pair{"joints", 2LL}, std::pair{"wheels", 3LL}}) {
    TempDir copy;
    const fs::path run = copy.path() / "run";
    fs::copy(path("run"), run, fs::copy_options::recursive);
    const auto log = run / "log.h5";
    const hid_t f = H5Fopen(log.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(f, 0);
    const hid_t a = H5Aopen(f, attribute, H5P_DEFAULT);
    H5Awrite(a, H5T_NATIVE_LLONG, &value);
    H5Aclose(a);
    H5Fclose(f);
    const auto r = runCcsim("render '" + run.string() + "' --quiet --out '" + (copy.path() / "film").string() + "'");
    EXPECT_EQ(r.exit_code, 3) << attribute << r.err;
    if (value == 0) {  // the datasets then have no columns to disagree with: the scenario's arm catches it
      EXPECT_NE(r.err.find(std::string("its ") + attribute + " attribute is 0"), std::string::npos) << r.err;
    }
    const auto m = runCcsim("montage '" + path("run").string() + "' '" + run.string() + "' --quiet --out '" +
                            (copy.path() / "montage").string() + "'");
    EXPECT_EQ(m.exit_code, 3) << m.err;
    EXPECT_FALSE(fs::exists(copy.path() / "film"));
    EXPECT_FALSE(fs::exists(copy.path() / "montage"));
  }
}

// The default output is named after the run directory as resolved, beside it: `cd RUN && ccsim render .` wrote
// RUN/.-render inside the run.
TEST_F(Render, TheDefaultOutputIsBesideTheRunWhateverItIsCalled) {
  TempDir copy;
  const fs::path run = copy.path() / "myrun";
  fs::copy(path("run"), run, fs::copy_options::recursive);
  const auto r = runCcsim("render . --quiet --set outputs.video=false --set outputs.snapshot_every_frames=0", "cd '" +
                          run.string() + "' &&");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::is_regular_file(copy.path() / "myrun-render" / "summary.json"));
  EXPECT_FALSE(fs::exists(run / ".-render"));
}

// Montage labels: an empty one (`--labels ,` captioned both tiles with the parent's name) and one that is not UTF-8
// (its bytes went raw into summary.json) are a bad command line; `--label` names one run, commas and all.
TEST_F(Render, MontageLabelsAreNamesAndMayHoldCommas) {
  TempDir out;
  const std::string runs = "'" + path("run").string() + "' '" + path("short").string() + "'";
  EXPECT_EQ(runCcsim("montage " + runs + " --quiet --labels , --out '" + (out.path() / "a").string() + "'").exit_code, 2);
  EXPECT_EQ(runCcsim("montage " + runs + " --quiet --labels \"$(printf '\\377\\376'),b\" --out '" + (out.path() / "b").string() + "'")
                .exit_code,
            2);
  const auto ok = runCcsim("montage " + runs + " --quiet --set outputs.video=false --label 'fig5b, as written' --label " +
                           "'ccc, robust' --out '" + (out.path() / "c").string() + "'");
  ASSERT_EQ(ok.exit_code, 0) << ok.err;
  const std::string summary = readFile(out.path() / "c" / "summary.json");
  EXPECT_NE(summary.find("fig5b, as written"), std::string::npos) << summary;
  EXPECT_NE(summary.find("ccc, robust"), std::string::npos) << summary;
  EXPECT_FALSE(fs::exists(out.path() / "a"));
  EXPECT_FALSE(fs::exists(out.path() / "b"));
}

TEST_F(Render, ThePublicationThemeIsLight) {
  const auto r = runCcsim("render " + path("run").string() + " --quiet --set render.theme=publication --set "
                          "outputs.video=false --set outputs.plots=false --set outputs.fig8=false --out " + path("pub").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto pub = render::readPng((path("pub") / "snapshots/frame_000005.png").string());
  const auto dark = render::readPng((path("run") / "snapshots/frame_000005.png").string());
  auto corner = [](const render::Image& im) {  // bottom-right pixel, red channel
    return im.rgba[(static_cast<std::size_t>(im.height - 1) * static_cast<std::size_t>(im.width) + static_cast<std::size_t>(im.width - 1)) * 4];
  };
  EXPECT_GT(corner(pub), 200) << "publication";
  EXPECT_LT(corner(dark), 140) << "presentation";
}

}  // namespace
}  // namespace ccsim::test
