// The run's name (the scenario key `name`) and the provenance summary.json records.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "run_ccsim.hpp"
#include "test_support.hpp"

using ccsim::test::readFile;
using ccsim::test::runCcsim;
using ccsim::test::sourcePath;
using ccsim::test::TempDir;
namespace fs = std::filesystem;

namespace {

const std::string kShort = " --no-render --set simulation.duration_s=0.05";

std::string smokeExtending(const std::string& extra) {
  return "extends: '" + sourcePath("scenarios/tests/smoke.yaml") + "'\n" + extra;
}

}  // namespace

// Without the key, the name is the file's; the effective scenario records it first, so that re-running a run's
// scenario.yaml (a file called scenario.yaml) keeps the run's name instead of becoming "scenario".
TEST(RunName, DefaultsToTheFileAndSurvivesRerunningTheEffectiveScenario) {
  TempDir dir;
  const auto file = dir.write("my_case.yaml", smokeExtending(""));
  const auto first = runCcsim("run '" + file.string() + "'" + kShort, "cd '" + dir.path().string() + "' &&");
  ASSERT_EQ(first.exit_code, 0) << first.err;
  const fs::path run = dir.path() / "out" / "my_case";  // ccsim run's default output directory
  ASSERT_TRUE(fs::exists(run / "summary.json"));
  const std::string scenario = readFile(run / "scenario.yaml");
  EXPECT_NE(scenario.find("\nname: \"my_case\"\n"), std::string::npos) << scenario.substr(0, 300);
  EXPECT_NE(readFile(run / "summary.json").find("\"name\": \"my_case\""), std::string::npos);

  // Re-run from a copy in another folder: the default output directory is again out/my_case, not out/scenario.
  TempDir elsewhere;
  fs::copy_file(run / "scenario.yaml", elsewhere.path() / "scenario.yaml");
  const auto again = runCcsim("run scenario.yaml" + kShort, "cd '" + elsewhere.path().string() + "' &&");
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_TRUE(fs::exists(elsewhere.path() / "out" / "my_case" / "summary.json"));
  EXPECT_FALSE(fs::exists(elsewhere.path() / "out" / "scenario"));
}

TEST(RunName, TheKeyNamesTheRunAndItsDefaultDirectory) {
  TempDir dir;
  const auto file = dir.write("a.yaml", smokeExtending("name: joint-pd_v2.1\n"));
  const auto r = runCcsim("run '" + file.string() + "'" + kShort, "cd '" + dir.path().string() + "' &&");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const fs::path run = dir.path() / "out" / "joint-pd_v2.1";
  ASSERT_TRUE(fs::exists(run / "summary.json"));
  EXPECT_NE(readFile(run / "summary.json").find("\"name\": \"joint-pd_v2.1\""), std::string::npos);
  EXPECT_FALSE(fs::exists(dir.path() / "out" / "a"));
}

// The name becomes a directory: a path, a parent reference or an empty name is refused at its line, with nothing
// written.
TEST(RunName, AnUnsafeNameIsAValidationErrorAtItsLine) {
  for (const std::string bad : {"../escape", "a/b", "..", "\"\"", "\"with space\""}) {
    TempDir dir;
    const auto file = dir.write("a.yaml", smokeExtending("name: " + bad + "\n"));
    const auto r = runCcsim("run '" + file.string() + "'" + kShort, "cd '" + dir.path().string() + "' &&");
    EXPECT_EQ(r.exit_code, 3) << bad;
    EXPECT_NE(r.err.find(file.string() + ":2:7: name: "), std::string::npos) << bad << ": " << r.err;
    EXPECT_FALSE(fs::exists(dir.path() / "out")) << bad;
    EXPECT_EQ(runCcsim("validate '" + file.string() + "'").exit_code, 3) << bad;
  }
}

// summary.json says which ccsim made it and of which effective scenario (SHA-256 of scenario.yaml past its two
// comment lines, which name the source file).
TEST(RunName, SummaryRecordsTheVersionAndTheEffectiveScenariosHash) {
  TempDir dir;
  const auto out = dir.path() / "run";
  const auto r = runCcsim("run '" + sourcePath("scenarios/tests/smoke.yaml") + "' --out '" + out.string() + "'" + kShort);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string version = runCcsim("--version").out;  // "ccsim X.Y.Z\n"
  const std::string summary = readFile(out / "summary.json");
  EXPECT_NE(summary.find("\"ccsim_version\": \"" + version.substr(6, version.find('\n') - 6) + "\""), std::string::npos)
      << summary;
  const fs::path hash_file = dir.path() / "hash.txt";
  ASSERT_EQ(std::system(("tail -n +3 '" + (out / "scenario.yaml").string() + "' | sha256sum > '" + hash_file.string() + "'").c_str()), 0);
  const std::string hash = readFile(hash_file);
  ASSERT_GE(hash.size(), 64u);
  EXPECT_NE(summary.find("\"effective_scenario_sha256\": \"" + hash.substr(0, 64) + "\""), std::string::npos)
      << summary;
}
