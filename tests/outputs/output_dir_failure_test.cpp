// Staged output directories on failure: the parents a run created go with it, --force replaces only a ccsim
// output directory, bad names are refused up front, and dead processes' staging directories are cleaned up.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>

#include "ccsim/outputs/output_dir.hpp"
#include "test_support.hpp"

using ccsim::outputs::checkOutputPath;
using ccsim::outputs::OutputDirError;
using ccsim::outputs::removeStaleStaging;
using ccsim::outputs::StagedOutputDir;
using ccsim::test::TempDir;
namespace fs = std::filesystem;

namespace {

void makeOutput(const fs::path& dir, const std::string& marker) {
  fs::create_directories(dir);
  std::ofstream(dir / "scenario.yaml") << marker;
  std::ofstream(dir / "summary.json") << "{}";
}

pid_t deadPid() {
  const pid_t pid = ::fork();
  if (pid == 0) ::_exit(0);
  ::waitpid(pid, nullptr, 0);
  return pid;
}

}  // namespace

TEST(OutputDirFailure, AbandonedRunRemovesTheParentsItCreated) {
  TempDir dir;
  fs::create_directories(dir.path() / "kept");
  {
    StagedOutputDir out(dir.path() / "kept" / "a" / "b" / "run", false);
    EXPECT_TRUE(fs::is_directory(dir.path() / "kept" / "a" / "b"));
  }
  EXPECT_TRUE(fs::exists(dir.path() / "kept"));  // it was there before
  EXPECT_TRUE(ccsim::test::isEmptyOrMissing(dir.path() / "kept"));
}

TEST(OutputDirFailure, CommittedRunKeepsItsParents) {
  TempDir dir;
  {
    StagedOutputDir out(dir.path() / "a" / "run", false);
    out.commit();
  }
  EXPECT_TRUE(fs::is_directory(dir.path() / "a" / "run"));
}

TEST(OutputDirFailure, ForceReplacesOnlyACcsimOutput) {
  TempDir dir;
  const auto file = dir.write("file", "x");
  EXPECT_THROW(StagedOutputDir(file, true), OutputDirError);
  EXPECT_TRUE(fs::exists(file));
  fs::create_directories(dir.path() / "foreign");
  EXPECT_THROW(checkOutputPath(dir.path() / "foreign", true), OutputDirError);
  EXPECT_THROW(StagedOutputDir(dir.path() / "foreign", true, ccsim::outputs::Replace::kCcsimOutput), OutputDirError);
  EXPECT_TRUE(fs::is_directory(dir.path() / "foreign"));
  makeOutput(dir.path() / "real", "old");
  fs::create_symlink(dir.path() / "real", dir.path() / "link");
  EXPECT_THROW(checkOutputPath(dir.path() / "link", true), OutputDirError);  // a link to one is not one
  fs::remove(dir.path() / "real" / "summary.json");
  fs::create_directory(dir.path() / "real" / "summary.json");  // not a regular file
  EXPECT_THROW(checkOutputPath(dir.path() / "real", true), OutputDirError);
  fs::remove(dir.path() / "real" / "summary.json");
  std::ofstream(dir.path() / "real" / "summary.json") << "{}";
  EXPECT_NO_THROW(checkOutputPath(dir.path() / "real", true));
  EXPECT_THROW(checkOutputPath(dir.path() / "real", false), OutputDirError);
  {
    StagedOutputDir out(dir.path() / "real", true, ccsim::outputs::Replace::kCcsimOutput);
    makeOutput(out.staging(), "new");
    out.commit();
  }
  EXPECT_EQ(ccsim::test::readFile(dir.path() / "real" / "scenario.yaml"), "new");
  EXPECT_FALSE(fs::exists(dir.path() / ("." + std::string("real.partial-") + std::to_string(::getpid()))));
}

TEST(OutputDirFailure, CommitRefusesWhatAppearedDuringTheRun) {
  TempDir dir;
  StagedOutputDir out(dir.path() / "run", true);
  std::ofstream(dir.path() / "run") << "appeared";
  EXPECT_THROW(out.commit(), OutputDirError);
  EXPECT_EQ(ccsim::test::readFile(dir.path() / "run"), "appeared");
}

TEST(OutputDirFailure, BadNamesAreRefused) {
  TempDir dir;
  EXPECT_THROW(checkOutputPath(dir.path() / "x" / "..", false), OutputDirError);
  EXPECT_THROW(checkOutputPath(dir.path() / ".", true), OutputDirError);
  EXPECT_THROW(checkOutputPath("/", true), OutputDirError);
  EXPECT_THROW(checkOutputPath(dir.path() / std::string(256, 'n') / "run", false), OutputDirError);
  EXPECT_THROW(checkOutputPath(dir.path() / std::string(250, 'n'), false), OutputDirError);
  EXPECT_NO_THROW(checkOutputPath(dir.path() / "run/", false));
  fs::create_symlink(dir.path() / "nowhere", dir.path() / "dangling");
  EXPECT_THROW(checkOutputPath(dir.path() / "dangling", false), OutputDirError);
  EXPECT_TRUE(ccsim::test::isEmptyOrMissing(dir.path() / "x"));
}

TEST(OutputDirFailure, StaleStagingOfDeadProcessesIsRemoved) {
  TempDir dir;
  const std::string dead = std::to_string(deadPid());
  fs::create_directories(dir.path() / (".run.partial-" + dead) / "snapshots");
  fs::create_directories(dir.path() / (".run.old-" + dead));
  fs::create_directories(dir.path() / (".run.partial-" + std::to_string(::getppid())));  // alive
  fs::create_directories(dir.path() / ".run.partial-abc");
  fs::create_directories(dir.path() / (".other.partial-" + dead));
  std::ofstream(dir.path() / (".run.partial-" + std::to_string(deadPid()))) << "a file, not a staging directory";
  EXPECT_EQ(removeStaleStaging(dir.path() / "run"), 2);
  EXPECT_FALSE(fs::exists(dir.path() / (".run.partial-" + dead)));
  EXPECT_FALSE(fs::exists(dir.path() / (".run.old-" + dead)));
  int left = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir.path())) ++left;
  EXPECT_EQ(left, 4);
  {
    StagedOutputDir out(dir.path() / "run", false);  // a new run cleans up too
  }
}
