// `ccsim sweep` end to end, the longer checks: shards merged equal one campaign; SIGINT leaves a resumable directory.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <thread>

#include "sweep_helpers.hpp"

namespace fs = std::filesystem;
using namespace ccsim::test;

TEST(SweepCampaign, ShardsMergedAreTheSingleMachineCampaign) {
  TempDir dir;
  const auto base = writeShortBase(dir);
  const auto c = writeCampaign(dir, "c.yaml", base.string(), 7);
  const auto whole = dir.path() / "whole";
  ASSERT_EQ(runCcsim("sweep " + q(c) + " --out " + q(whole) + " --jobs 2 --quiet").exit_code, 0);
  std::string dirs;
  for (int i = 0; i < 3; ++i) {
    const auto s = dir.path() / ("shard" + std::to_string(i));
    const auto r = runCcsim("sweep " + q(c) + " --shard " + std::to_string(i) + "/3 --out " + q(s) + " --quiet");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    dirs += " " + q(s);
  }
  const auto merged = dir.path() / "merged";
  const auto r = runCcsim("sweep-merge " + q(merged) + dirs);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(csvWithoutTiming(merged / "results.csv"), csvWithoutTiming(whole / "results.csv"));
  EXPECT_EQ(jsonWithoutExecution(merged / "campaign.json"), jsonWithoutExecution(whole / "campaign.json"));
  // The same runs are kept whole (their telemetry), the others keep their summary.
  for (long k = 0; k < 7; ++k) {
    const auto rd = "runs/" + std::to_string(k);
    EXPECT_EQ(fs::exists(merged / rd / "telemetry.csv"), fs::exists(whole / rd / "telemetry.csv")) << k;
    EXPECT_TRUE(fs::exists(merged / rd / "summary.json")) << k;
  }
  for (const char* plot : {"plots/contact.peak_force_N.hist.svg", "plots/attitude.max_error_deg.cdf.svg",
                           "plots/pass_fail_scatter.svg"})
    EXPECT_EQ(readFile(merged / plot), readFile(whole / plot)) << plot;
  // A missing shard or a shard twice is refused.
  EXPECT_EQ(runCcsim("sweep-merge " + q(dir.path() / "m2") + " " + q(dir.path() / "shard0")).exit_code, 3);
  EXPECT_EQ(runCcsim("sweep-merge " + q(dir.path() / "m3") + dirs + " " + q(dir.path() / "shard0")).exit_code, 3);
  EXPECT_FALSE(fs::exists(dir.path() / "m2"));
}

TEST(SweepCampaign, SigintLeavesAResumableDirectory) {
  TempDir dir;
  const auto base = writeShortBase(dir, "1.5");
  const auto c = writeCampaign(dir, "c.yaml", base.string(), 8);
  const auto out = dir.path() / "out";
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const std::string cs = c.string(), os = out.string();
    ::execl(CCSIM_EXE, CCSIM_EXE, "sweep", cs.c_str(), "--out", os.c_str(), "--jobs", "2", "--quiet",
            static_cast<char*>(nullptr));
    ::_exit(127);
  }
  // Wait for two recorded runs in the staging directory, then interrupt.
  const auto staging = dir.path() / (".out.partial-" + std::to_string(pid));
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  for (;;) {
    int recorded = 0;
    std::error_code ec;
    for (fs::directory_iterator it(staging / "runs", ec), end; !ec && it != end; it.increment(ec))
      recorded += fs::exists(it->path() / "run.json");
    if (recorded >= 2 || std::chrono::steady_clock::now() > deadline) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ::kill(pid, SIGINT);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);
  ASSERT_TRUE(fs::exists(out / "state.json"));
  EXPECT_NE(readFile(out / "state.json").find("\"complete\": false"), std::string::npos);
  EXPECT_FALSE(fs::exists(out / "campaign.json"));
  EXPECT_FALSE(fs::exists(staging));
  int recorded = 0;
  for (const auto& e : fs::directory_iterator(out / "runs")) {
    // Every run directory left is a recorded run: no partial run, no run's staging directory.
    EXPECT_TRUE(fs::exists(e.path() / "run.json")) << e.path();
    EXPECT_FALSE(fs::exists(e.path() / "sim")) << e.path();
    ++recorded;
  }
  EXPECT_GE(recorded, 2);
  EXPECT_LT(recorded, 8);
  // --resume completes it; the result is the uninterrupted campaign's.
  const auto r = runCcsim("sweep " + q(c) + " --out " + q(out) + " --resume --jobs 2 --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto fresh = dir.path() / "fresh";
  ASSERT_EQ(runCcsim("sweep " + q(c) + " --out " + q(fresh) + " --jobs 2 --quiet").exit_code, 0);
  EXPECT_EQ(csvWithoutTiming(out / "results.csv"), csvWithoutTiming(fresh / "results.csv"));
  EXPECT_EQ(jsonWithoutExecution(out / "campaign.json"), jsonWithoutExecution(fresh / "campaign.json"));
  // Resuming another campaign into it is refused.
  const auto other = writeCampaign(dir, "other.yaml", base.string(), 9);
  EXPECT_EQ(runCcsim("sweep " + q(other) + " --out " + q(out) + " --resume --quiet").exit_code, 4);
}
