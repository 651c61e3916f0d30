#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>

#include "ccsim/compare/report.hpp"
#include "ccsim/compare/run_compare.hpp"
#include "media_test_support.hpp"
#include "test_support.hpp"

namespace ccsim::compare {
namespace {

namespace fs = std::filesystem;

const char* kTelemetry = "t_s,contact_force_N,q1_deg\n0,0,10\n0.1,1.5,10.5\n0.2,3.25,11\n";
const char* kSummary = "{\n  \"contact\": {\n    \"peak_force_N\": 3.25\n  },\n  \"timing\": {\n    \"wall_s\": 0.5\n  }\n}\n";

// A run directory as ccsim run writes one, with a figure, a snapshot and a video.
fs::path makeRun(const ccsim::test::TempDir& dir, const std::string& name) {
  const fs::path run = dir.path() / name;
  dir.write(name + "/scenario.yaml", "simulation:\n  duration_s: 0.2\n");
  dir.write(name + "/telemetry.csv", kTelemetry);
  dir.write(name + "/summary.json", kSummary);
  dir.write(name + "/log.h5", "not compared");
  fs::create_directories(run / "snapshots");
  render::writePng((run / "fig8.png").string(), test::pattern(200, 100));
  render::writePng((run / "snapshots" / "frame_000000.png").string(), test::pattern(64, 48));
  test::writeVideo((run / "video.mp4").string(), 4);
  return run;
}

std::vector<std::string> lines(const RunComparison& c) {
  std::vector<std::string> out;
  for (const auto& f : c.files) out.push_back(f.line());
  return out;
}

// Runs python3 (a dependency of the build: scripts/install-deps.sh) on `script` with the file as argv[1].
int python(const std::string& script, const fs::path& file) {
  const std::string cmd = "python3 -c '" + script + "' '" + file.string() + "'";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(RunCompare, IdenticalRunsPassFileByFile) {
  ccsim::test::TempDir dir;
  const fs::path a = makeRun(dir, "a"), b = dir.path() / "b";
  fs::copy(a, b, fs::copy_options::recursive);
  const RunComparison c = compareRuns(a, b, defaultTolerances(), {});
  EXPECT_EQ(c.verdict(), Verdict::Pass);
  EXPECT_EQ(exitCode(c.verdict()), 0);
  const std::vector<std::string> expected = {
      "PASS telemetry.csv (3 columns, 3 rows; identical values)",
      "PASS summary.json (1 keys, 1 ignored (timing.wall_s); identical values)",
      "PASS scenario.yaml (identical)",
      "PASS fig8.png (byte-identical)",
      "PASS snapshots/frame_000000.png (byte-identical)",
      "PASS video.mp4 (byte-identical)"};
  EXPECT_EQ(lines(c), expected);
  EXPECT_EQ(c.not_compared, std::vector<std::string>{"log.h5"});
}

TEST(RunCompare, DifferencesFailEachFileOnItsOwn) {
  ccsim::test::TempDir dir;
  const fs::path a = makeRun(dir, "a"), b = dir.path() / "b";
  fs::copy(a, b, fs::copy_options::recursive);
  dir.write("b/telemetry.csv", "t_s,contact_force_N,q1_deg\n0,0,10\n0.1,1.75,10.5\n0.2,3.25,11\n");
  dir.write("b/summary.json", "{\"contact\": {\"peak_force_N\": 3.25}, \"timing\": {\"wall_s\": 7}}");
  dir.write("b/scenario.yaml", "simulation:\n  duration_s: 0.3\n");
  Image fig = test::pattern(200, 100);
  test::fill(fig, 0, 0, 20, 20, 0, 0, 0);
  render::writePng((b / "fig8.png").string(), fig);
  fs::remove(b / "snapshots" / "frame_000000.png");
  test::writeVideo((b / "video.mp4").string(), 4, 2);
  const RunComparison c = compareRuns(a, b, defaultTolerances(), {dir.path() / "diffs"});
  EXPECT_EQ(c.verdict(), Verdict::Fail);
  EXPECT_EQ(exitCode(c.verdict()), 1);
  const auto l = lines(c);
  ASSERT_EQ(l.size(), 6u);
  EXPECT_EQ(l[0].rfind("FAIL telemetry.csv (3 columns, 3 rows; 1 of 3 columns outside tolerance: contact_force_N "
                       "|Δ| 0.25 at t = 0.1 s",
                       0),
            0u)
      << l[0];
  EXPECT_EQ(l[1], "PASS summary.json (1 keys, 1 ignored (timing.wall_s); identical values)") << "wall time excluded";
  EXPECT_EQ(l[2], "NOTE scenario.yaml (differs from line 2: REF '  duration_s: 0.2', NEW '  duration_s: 0.3'; the "
                  "runs' inputs, not compared)");
  EXPECT_EQ(l[3].rfind("FAIL fig8.png (200x100, 400 pixels over 12 (2 %", 0), 0u) << l[3];
  EXPECT_EQ(l[4], "FAIL snapshots/frame_000000.png (missing in NEW)");
  EXPECT_EQ(l[5].rfind("FAIL video.mp4 (4 frames 64x48; 1 frame outside tolerance (2), the first frame 2 (t = 0.2 s)",
                       0),
            0u)
      << l[5];
  EXPECT_TRUE(fs::exists(dir.path() / "diffs" / "fig8.diff.png"));
  EXPECT_TRUE(fs::exists(dir.path() / "diffs" / "video.frame_000002.expected.png"));
}

TEST(RunCompare, IgnoredFilesAreSkippedAndExtraFilesFail) {
  ccsim::test::TempDir dir;
  const fs::path a = makeRun(dir, "a"), b = dir.path() / "b";
  fs::copy(a, b, fs::copy_options::recursive);
  fs::create_directories(b / "plots");
  render::writePng((b / "plots" / "force.png").string(), test::pattern(20, 20));
  test::writeVideo((b / "video.mp4").string(), 4, 1);
  Tolerances t = defaultTolerances();
  t.ignore = {"video.mp4"};
  const RunComparison c = compareRuns(a, b, t, {});
  const auto l = lines(c);
  EXPECT_NE(std::find(l.begin(), l.end(), "FAIL plots/force.png (not in REF)"), l.end());
  EXPECT_NE(std::find(l.begin(), l.end(), "SKIP video.mp4 (ignored by the tolerance file)"), l.end());
}

TEST(RunCompare, MissingAndForeignDirectoriesAreRunErrors) {
  ccsim::test::TempDir dir;
  const fs::path a = makeRun(dir, "a");
  try {
    compareRuns(a, dir.path() / "nope", defaultTolerances(), {});
    FAIL() << "no error";
  } catch (const RunError& e) {
    EXPECT_EQ(std::string(e.what()), "NEW " + (dir.path() / "nope").string() + ": not a run directory: no such file");
  }
  dir.write("foreign/readme.txt", "x");
  try {
    compareRuns(dir.path() / "foreign", a, defaultTolerances(), {});
    FAIL() << "no error";
  } catch (const RunError& e) {
    EXPECT_NE(std::string(e.what()).find("REF " + (dir.path() / "foreign").string() +
                                         ": not a ccsim run directory: scenario.yaml is"),
              std::string::npos)
        << e.what();
  }
}

TEST(RunCompare, AnUnreadableTelemetryFileIsAnError) {
  ccsim::test::TempDir dir;
  const fs::path a = makeRun(dir, "a"), b = dir.path() / "b";
  fs::copy(a, b, fs::copy_options::recursive);
  dir.write("b/telemetry.csv", "t_s,contact_force_N,q1_deg\n0,0,zero\n");
  const RunComparison c = compareRuns(a, b, defaultTolerances(), {});
  EXPECT_EQ(c.verdict(), Verdict::Error);
  EXPECT_EQ(exitCode(c.verdict()), 3);
  EXPECT_EQ(c.files[0].line(),
            "ERROR telemetry.csv (" + (b / "telemetry.csv").string() + ":2:5: column q1_deg: not a number: 'zero')");
}

TEST(Reports, JsonParsesAndJUnitIsWellFormedWithOneTestcasePerFile) {
  ccsim::test::TempDir dir;
  const fs::path a = makeRun(dir, "a"), b = dir.path() / "b";
  fs::copy(a, b, fs::copy_options::recursive);
  dir.write("b/telemetry.csv", "t_s,contact_force_N,q1_deg\n0,0,10\n0.1,1.5,10.5\n0.2,3.25,11.5\n");
  const Tolerances t = defaultTolerances();
  const RunComparison c = compareRuns(a, b, t, {});
  const fs::path json = dir.path() / "report.json", xml = dir.path() / "report.xml";
  writeReport(json.string(), c, t, {});
  writeReport(xml.string(), c, t, {});
  // Parsed by Python's own parsers, not ours.
  EXPECT_EQ(python("import json,sys; r=json.load(open(sys.argv[1])); "
                   "assert r[\"verdict\"]==\"fail\" and r[\"exit_code\"]==1, r[\"verdict\"]; "
                   "f=r[\"files\"][0]; assert f[\"file\"]==\"telemetry.csv\" and f[\"verdict\"]==\"fail\"; "
                   "c=[x for x in f[\"data\"][\"columns\"] if x[\"name\"]==\"q1_deg\"][0]; "
                   "assert c[\"max_abs_error\"]==0.5 and c[\"max_abs_error_t_s\"]==0.2, c; "
                   "assert len(r[\"files\"])==6",
                   json),
            0);
  EXPECT_EQ(python("import sys, xml.etree.ElementTree as E; s=E.parse(sys.argv[1]).getroot(); "
                   "assert s.tag==\"testsuites\" and s.get(\"tests\")==\"6\" and s.get(\"failures\")==\"1\"; "
                   "cases=s.findall(\"testsuite/testcase\"); assert len(cases)==6, len(cases); "
                   "bad=[c.get(\"name\") for c in cases if c.find(\"failure\") is not None]; "
                   "assert bad==[\"telemetry.csv\"], bad",
                   xml),
            0);
  // Nothing is left under a temporary name.
  for (const auto& e : fs::directory_iterator(dir.path()))
    EXPECT_EQ(e.path().filename().string().find(".partial"), std::string::npos) << e.path();
  EXPECT_THROW(writeReport((dir.path() / "report.txt").string(), c, t, {}), WriteError);
  EXPECT_THROW(writeReport((dir.path() / "no" / "such" / "r.json").string(), c, t, {}), WriteError);
}

TEST(Reports, XmlEscapesWhatMessagesContain) {
  RunComparison c;
  c.ref = "a&b";
  c.actual = "<new>";
  FileResult f;
  f.file = "x\"y'.png";
  f.verdict = Verdict::Fail;
  f.message = "a < b & c > d \x01";
  c.files.push_back(f);
  const std::string x = junitReport(c, defaultTolerances(), {});
  EXPECT_NE(x.find("name=\"x&quot;y&apos;.png\""), std::string::npos) << x;
  EXPECT_NE(x.find("message=\"a &lt; b &amp; c &gt; d \""), std::string::npos) << x;
  EXPECT_NE(x.find("value=\"a&amp;b\""), std::string::npos) << x;
}

}  // namespace
}  // namespace ccsim::compare
