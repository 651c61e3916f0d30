// The ccsim command line: help, version, exit codes, and that failures create no output.
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <filesystem>
#include <fstream>

#include "run_ccsim.hpp"
#include "test_support.hpp"

using ccsim::test::runCcsim;
using ccsim::test::sourcePath;
using ccsim::test::TempDir;
namespace fs = std::filesystem;

TEST(Cli, VersionAndHelp) {
  const auto v = runCcsim("--version");
  EXPECT_EQ(v.exit_code, 0);
  EXPECT_EQ(v.out.rfind("ccsim ", 0), 0u);
  for (const char* cmd : {"--help", "run --help", "validate --help", "schema --help"}) {
    const auto h = runCcsim(cmd);
    EXPECT_EQ(h.exit_code, 0) << cmd;
    EXPECT_NE(h.out.find("usage: ccsim"), std::string::npos) << cmd;
  }
}

TEST(Cli, UsageErrorsExitWithTwo) {
  EXPECT_EQ(runCcsim("").exit_code, 2);
  EXPECT_EQ(runCcsim("fly").exit_code, 2);
  EXPECT_EQ(runCcsim("run").exit_code, 2);
  const auto r = runCcsim("run a.yaml --bogus");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("unknown option '--bogus'"), std::string::npos);
}

TEST(Cli, ValidateAcceptsTheShippedScenarios) {
  const auto r = runCcsim("validate '" + sourcePath("scenarios/demo/approach_joint_pd.yaml") + "'");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("valid"), std::string::npos);
}

TEST(Cli, InvalidScenarioExitsWithThreeAndCreatesNothing) {
  TempDir dir;
  const auto bad = dir.write("bad.yaml", "extends: '" + sourcePath("scenarios/tests/smoke.yaml") +
                                             "'\nsystem:\n  base:\n    mass_kg: -1\n");
  const auto out = dir.path() / "out";
  const auto r = runCcsim("run '" + bad.string() + "' --out '" + out.string() + "'");
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.err.find(bad.string() + ":4:14: system.base.mass_kg: out of range"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
  // Nothing beside it either (no staging directory left behind).
  int entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir.path())) ++entries;
  EXPECT_EQ(entries, 1);
  const auto v = runCcsim("validate '" + bad.string() + "'");
  EXPECT_EQ(v.exit_code, 3);
}

TEST(Cli, BadOverrideIsAnInvalidScenario) {
  TempDir dir;
  const auto out = dir.path() / "out";
  const auto r = runCcsim("run '" + sourcePath("scenarios/tests/smoke.yaml") + "' --out '" + out.string() +
                          "' --set render.font=/nonexistent/font.ttf");
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.err.find("<command line --set #1>:1:1: render.font: no such file: /nonexistent/font.ttf"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST(Cli, ExistingOutputNeedsForce) {
  TempDir dir;
  const auto out = dir.path() / "out";
  fs::create_directories(out);
  std::ofstream(out / "keep.txt") << "mine";
  const auto r = runCcsim("run '" + sourcePath("scenarios/tests/smoke.yaml") + "' --no-render --out '" +
                          out.string() + "'");
  EXPECT_EQ(r.exit_code, 4);
  EXPECT_NE(r.err.find("already exists"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::exists(out / "keep.txt"));
}

TEST(Cli, MissingShadersFailAtStartUpWithNoOutput) {
  TempDir dir;
  const auto out = dir.path() / "out";
  const auto r = runCcsim("run '" + sourcePath("scenarios/tests/smoke.yaml") + "' --quiet --out '" + out.string() + "'",
                          "CCSIM_DATA_DIR='" + (dir.path() / "nowhere").string() + "'");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find((dir.path() / "nowhere" / "shaders").string()), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

// The realistic look's generated meshes are loaded at the renderer's start-up: a data folder without them fails
// before any output exists, naming the look and the missing file.
TEST(Cli, MissingGeneratedMeshesFailAtStartUpWithNoOutput) {
  TempDir dir;
  const fs::path data = dir.path() / "data";
  fs::create_directories(data / "assets" / "meshes");
  fs::copy(sourcePath("shaders"), data / "shaders");
  for (const char* unit : {"unit_box.obj", "unit_cylinder.obj"})
    fs::copy_file(sourcePath(std::string("assets/meshes/") + unit), data / "assets" / "meshes" / unit);
  const auto out = dir.path() / "out";
  const auto r = runCcsim("run '" + sourcePath("scenarios/tests/smoke.yaml") + "' --quiet --out '" + out.string() + "'",
                          "CCSIM_DATA_DIR='" + data.string() + "'");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("render.look: realistic"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find((data / "assets" / "meshes" / "chaser_bus.obj").string()), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
  // The plain look needs only the unit meshes.
  EXPECT_EQ(runCcsim("run '" + sourcePath("scenarios/tests/smoke.yaml") + "' --quiet --out '" + out.string() +
                         "' --set render.look=plain --set simulation.duration_s=0.3",
                     "CCSIM_DATA_DIR='" + data.string() + "'").exit_code, 0);
}

// A corrupt mesh named in the scenario fails the renderer's start-up, naming the key (with file and line)
// and the resolved path, before any output exists; a missing one is a validation error.
TEST(Cli, CorruptMeshNamesTheScenarioKeyAndPathWithNoOutput) {
  TempDir dir;
  const auto mesh = dir.write("broken.obj", "v 0 0 0\nf 1 2 3 4 5\nthis is not an OBJ file\n");
  const auto scenario = dir.write("mesh.yaml", "extends: '" + sourcePath("scenarios/tests/smoke.yaml") +
                                                   "'\nrender:\n  meshes:\n    target: broken.obj\n");
  const auto out = dir.path() / "out";
  const auto r = runCcsim("run '" + scenario.string() + "' --quiet --out '" + out.string() + "'");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find(scenario.string() + ":4:13: render.meshes.target"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(mesh.string()), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));

  const auto missing = dir.write("missing.yaml", "extends: '" + sourcePath("scenarios/tests/smoke.yaml") +
                                                     "'\nrender:\n  meshes:\n    base: nowhere.glb\n");
  const auto m = runCcsim("run '" + missing.string() + "' --quiet --out '" + out.string() + "'");
  EXPECT_EQ(m.exit_code, 3);
  EXPECT_NE(m.err.find("render.meshes.base: no such file: " + (dir.path() / "nowhere.glb").string()),
            std::string::npos)
      << m.err;
  EXPECT_FALSE(fs::exists(out));
}

// A rendered run that diverges part-way (here at t = 0.925 s: rate noise far beyond any sensor's) stops with the
// error and leaves nothing behind: no output directory, no staging directory, although the render and encoder
// threads were writing snapshots and video into it when the plant stopped.
TEST(Cli, RenderedRunThatDivergesLeavesNoOutput) {
  TempDir dir;
  const auto out = dir.path() / "out";
  const auto r = runCcsim("run '" + sourcePath("scenarios/variants/ccc_nonideal_target_accel.yaml") +
                          "' --quiet --out '" + out.string() +
                          "' --set sensors.encoder_resolution_rad=1e-7 --set sensors.velocity_difference_period_s=1.6667e-6"
                          " --set render.width=160 --set render.height=120 --set outputs.snapshot_every_frames=1"
                          " --set outputs.plots=false");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("simulation diverged at t = 0.9"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
  EXPECT_TRUE(fs::is_empty(dir.path())) << "something was left in " << dir.path();
}

TEST(Cli, CorruptFontNamesTheScenarioKeyAndPathWithNoOutput) {
  TempDir dir;
  const auto font = dir.write("font.ttf", std::string(200, 'x'));
  const auto out = dir.path() / "out";
  const auto r = runCcsim("run '" + sourcePath("scenarios/tests/smoke.yaml") + "' --quiet --out '" + out.string() +
                          "' --set render.font='" + font.string() + "'");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("render.font = " + font.string()), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("not a TrueType/OpenType font: " + font.string()), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

// An index past any list in a --set path is an invalid scenario (exit 3), not an uncaught
// std::out_of_range (exit 134); a write error on standard output is a failure (exit 1), not exit 0.
TEST(Cli, HugeListIndexAndFullStdoutAreErrors) {
  const auto r = runCcsim("validate '" + sourcePath("scenarios/paper/fig5a_ccc_ideal.yaml") +
                          "' --set system.arm.links.99999999999999999999.mass_kg=1");
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.err.find("system.arm.links.99999999999999999999: index out of range"), std::string::npos) << r.err;
  if (fs::exists("/dev/full")) {  // runCcsim redirects stdout itself: this one goes to the full device
    TempDir dir;
    const auto err = dir.path() / "err.txt";
    const int status =
        std::system(("'" + std::string(CCSIM_EXE) + "' schema >/dev/full 2>'" + err.string() + "'").c_str());
    EXPECT_EQ(WIFEXITED(status) ? WEXITSTATUS(status) : -1, 1);
    EXPECT_NE(ccsim::test::readFile(err).find("cannot write to standard output"), std::string::npos);
  }
}

// A rendered run shorter than one frame would write an MP4 with no stream and report render.video: true, so it is an
// invalid scenario for a rendered run (exit 3, nothing written); without rendering it runs.
TEST(Cli, RenderedRunShorterThanOneFrameIsRefused) {
  TempDir dir;
  const auto out = dir.path() / "short";
  const std::string base = "run '" + sourcePath("scenarios/paper/fig5a_ccc_ideal.yaml") +
                           "' --quiet --set simulation.duration_s=0.02 --out '" + out.string() + "'";
  const auto rendered = runCcsim(base);
  EXPECT_EQ(rendered.exit_code, 3) << rendered.err;
  EXPECT_NE(rendered.err.find("simulation.duration_s: a rendered run needs at least one frame"), std::string::npos)
      << rendered.err;
  EXPECT_FALSE(fs::exists(out));
  const auto plain = runCcsim(base + " --no-render");
  EXPECT_EQ(plain.exit_code, 0) << plain.err;
  EXPECT_TRUE(fs::exists(out / "summary.json"));
}

// The renderer's files are required only by a run that renders. A missing font fails validation
// and a rendered run (exit 3, file:line of the key), and is no problem with --no-render or render.enabled: false.
TEST(Cli, TheFontIsRequiredOnlyWhenRendering) {
  TempDir dir;
  const std::string scenario = "'" + sourcePath("scenarios/paper/fig5a_ccc_ideal.yaml") + "'";
  const std::string font = " --set render.font=/nonexistent/ccsim-font.ttf --set simulation.duration_s=0.1";
  const auto rendered = runCcsim("run " + scenario + font + " --quiet --out '" + (dir.path() / "a").string() + "'");
  EXPECT_EQ(rendered.exit_code, 3) << rendered.err;
  EXPECT_NE(rendered.err.find("render.font: no such file: /nonexistent/ccsim-font.ttf"), std::string::npos)
      << rendered.err;
  EXPECT_EQ(runCcsim("validate " + scenario + font).exit_code, 3);
  EXPECT_EQ(runCcsim("validate " + scenario + font + " --set render.enabled=false").exit_code, 0);
  const auto plain =
      runCcsim("run " + scenario + font + " --quiet --no-render --out '" + (dir.path() / "b").string() + "'");
  EXPECT_EQ(plain.exit_code, 0) << plain.err;
}

// `--` ends the options, so a scenario whose name starts with '-' can be named.
TEST(Cli, DoubleDashEndsTheOptions) {
  TempDir dir;
  const auto file = dir.path() / "-dash.yaml";
  {
    std::ofstream out(file);
    out << "extends: '" << sourcePath("scenarios/paper/fig5a_ccc_ideal.yaml") << "'\n";
  }
  const std::string cd = "cd '" + dir.path().string() + "' && ";
  EXPECT_EQ(runCcsim("validate -dash.yaml", cd).exit_code, 2);  // an unknown option
  const auto r = runCcsim("validate -- -dash.yaml", cd);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("-dash.yaml: valid"), std::string::npos) << r.out;
}

// A directory, FIFO or device where a file is expected is named as what it is, not "no such file".
TEST(Cli, WhatIsThereInsteadOfAFileIsNamed) {
  TempDir dir;
  const auto d = runCcsim("validate '" + dir.path().string() + "'");
  EXPECT_EQ(d.exit_code, 3);
  EXPECT_NE(d.err.find("the scenario is a directory, not a file"), std::string::npos) << d.err;
  const auto fifo = dir.path() / "fifo.yaml";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const auto f = runCcsim("validate '" + fifo.string() + "'");
  EXPECT_EQ(f.exit_code, 3);
  EXPECT_NE(f.err.find("the scenario is a FIFO, not a regular file"), std::string::npos) << f.err;
  const auto mesh = runCcsim("validate '" + sourcePath("scenarios/paper/fig5a_ccc_ideal.yaml") +
                             "' --set render.meshes.target=/dev/null");
  EXPECT_EQ(mesh.exit_code, 3);
  EXPECT_NE(mesh.err.find("render.meshes.target: a character device, not a regular file: /dev/null"), std::string::npos)
      << mesh.err;
}
