// Staged output directories: nothing appears until commit; --force replaces; failures leave nothing.
#include <gtest/gtest.h>

#include "ccsim/outputs/output_dir.hpp"
#include <unistd.h>

#include <fstream>

#include "test_support.hpp"

using ccsim::outputs::OutputDirError;
using ccsim::outputs::StagedOutputDir;
using ccsim::test::TempDir;
namespace fs = std::filesystem;

TEST(OutputDir, AppearsOnlyOnCommit) {
  TempDir dir;
  const auto final_dir = dir.path() / "run";
  {
    StagedOutputDir out(final_dir, false);
    std::ofstream(out.staging() / "a.txt") << "x";
    EXPECT_FALSE(fs::exists(final_dir));
    out.commit();
  }
  EXPECT_TRUE(fs::exists(final_dir / "a.txt"));
  // No staging leftovers beside it.
  int entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir.path())) ++entries;
  EXPECT_EQ(entries, 1);
}

TEST(OutputDir, AbandonedRunLeavesNothing) {
  TempDir dir;
  {
    StagedOutputDir out(dir.path() / "run", false);
    std::ofstream(out.staging() / "a.txt") << "x";
  }
  EXPECT_TRUE(ccsim::test::isEmptyOrMissing(dir.path()));
}

TEST(OutputDir, ExistingDirectoryNeedsForce) {
  TempDir dir;
  fs::create_directories(dir.path() / "run");
  std::ofstream(dir.path() / "run" / "old.txt") << "old";
  EXPECT_THROW(StagedOutputDir(dir.path() / "run", false), OutputDirError);
  {
    StagedOutputDir out(dir.path() / "run", true);
    std::ofstream(out.staging() / "new.txt") << "new";
    EXPECT_TRUE(fs::exists(dir.path() / "run" / "old.txt"));  // untouched until commit
    out.commit();
  }
  EXPECT_FALSE(fs::exists(dir.path() / "run" / "old.txt"));
  EXPECT_TRUE(fs::exists(dir.path() / "run" / "new.txt"));
}

TEST(OutputDir, UnwritableParentFailsAtStart) {
  if (::geteuid() == 0) {
    // root ignores permission bits; a path under a regular file is unwritable for everyone.
    TempDir dir;
    std::ofstream(dir.path() / "file") << "x";
    EXPECT_THROW(StagedOutputDir(dir.path() / "file" / "run", false), OutputDirError);
    return;
  }
  TempDir dir;
  fs::permissions(dir.path(), fs::perms::owner_read | fs::perms::owner_exec);
  EXPECT_THROW(StagedOutputDir(dir.path() / "run", false), OutputDirError);
  fs::permissions(dir.path(), fs::perms::owner_all);
}
