// `ccsim sweep` end to end through the real executable, with a few very short runs.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdlib>

#include "sweep_helpers.hpp"

namespace fs = std::filesystem;
using namespace ccsim::test;

TEST(Sweep, BadCampaignIsRefusedWithItsLineAndLeavesNoOutput) {
  TempDir dir;
  const auto base = writeShortBase(dir);
  const auto c = dir.write("bad.yaml", "base: " + base.string() +
                                           "\nruns: 2\ndispersions:\n  system.target.mass_kgx: {uniform: {min: 1, max: 2}}\n");
  const auto r = runCcsim("sweep " + q(c) + " --out " + q(dir.path() / "out"));
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.err.find("bad.yaml:4:3: dispersions.system.target.mass_kgx: unknown scenario key"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir.path() / "out"));
  for (const auto& e : fs::directory_iterator(dir.path())) EXPECT_EQ(e.path().filename().string().find(".out"), std::string::npos);
  EXPECT_EQ(runCcsim("sweep " + q(c) + " --shard 3/2").exit_code, 2);
  EXPECT_EQ(runCcsim("sweep " + q(c) + " --jobs 0").exit_code, 2);
  EXPECT_EQ(runCcsim("sweep").exit_code, 2);
}

TEST(Sweep, ARunThatDivergesIsARecordedFailure) {
  TempDir dir;
  const auto base = writeShortBase(dir, "0.1");
  // natural frequency 3000 rad/s diverges within milliseconds (ccsim run exits 1, "simulation diverged ...").
  const auto c = dir.write("div.yaml", "base: " + base.string() + R"(
runs: 4
seed: 2
dispersions:
  controller.joint_pd.natural_frequency_radps: {choice: [4, 3000]}
criteria: ["contact.losses == 0"]
)");
  const auto out = dir.path() / "out";
  const auto r = runCcsim("sweep " + q(c) + " --out " + q(out) + " --jobs 2 --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = ccsim::campaign::parseJson(readFile(out / "campaign.json"));
  const std::string csv = readFile(out / "results.csv");
  int diverged = 0, ok = 0;
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    if (line.find(",3000,diverged,1,false,false,") != std::string::npos) ++diverged;
    if (line.find(",4,ok,0,true,true,") != std::string::npos) ++ok;
  }
  EXPECT_EQ(diverged + ok, 4) << csv;
  EXPECT_GT(diverged, 0) << csv;
  EXPECT_EQ(j.find("outcomes")->find("diverged")->asNumber(), diverged);
  EXPECT_EQ(j.find("success")->find("passed")->asNumber(), ok);
  // The diverged run's record keeps the message and its scenario.
  for (long k = 0; k < 4; ++k) {
    const auto rec = ccsim::campaign::parseJson(readFile(out / "runs" / std::to_string(k) / "run.json"));
    EXPECT_TRUE(fs::exists(out / "runs" / std::to_string(k) / "short.yaml"));
    if (rec.find("status")->asString() == "diverged") {
      EXPECT_NE(rec.find("message")->asString().find("simulation diverged at t ="), std::string::npos);
    }
  }
}

// run_time_limit_s stops a run that runs past it (SIGTERM: the run removes its own staging directory): a "timeout",
// a failure with its message, its scenario kept, no sim/ left. A 600 s run of the short base (about 14 s of wall time
// here: 60 s took 1.4 s) is stopped at 0.5 s; runs of 0.3 s under a 60 s limit pass.
TEST(Sweep, ARunPastItsTimeLimitIsStoppedAndRecordedAsATimeout) {
  TempDir dir;
  const auto slow = writeShortBase(dir, "600");
  const auto c = dir.write("slow.yaml", "base: " + slow.string() + R"(
runs: 2
seed: 3
run_time_limit_s: 0.5
criteria: ["contact.losses == 0"]
)");
  const auto out = dir.path() / "out";
  const auto t0 = std::chrono::steady_clock::now();
  const auto r = runCcsim("sweep " + q(c) + " --out " + q(out) + " --jobs 2 --quiet");
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_LT(wall_s, 10.0);  // stopped, not run to its end
  const auto j = ccsim::campaign::parseJson(readFile(out / "campaign.json"));
  EXPECT_EQ(j.find("outcomes")->find("timeout")->asNumber(), 2);
  EXPECT_EQ(j.find("success")->find("passed")->asNumber(), 0);
  for (long k = 0; k < 2; ++k) {
    const fs::path rd = out / "runs" / std::to_string(k);
    const auto rec = ccsim::campaign::parseJson(readFile(rd / "run.json"));
    EXPECT_EQ(rec.find("status")->asString(), "timeout");
    EXPECT_NE(rec.find("message")->asString().find("run_time_limit_s = 0.5 s"), std::string::npos);
    EXPECT_TRUE(fs::exists(rd / "short.yaml"));
    EXPECT_FALSE(fs::exists(rd / "sim"));
  }
  // A limit the runs keep to changes nothing but the campaign file.
  const auto fast = writeShortBase(dir, "0.3");
  const auto c2 = writeCampaign(dir, "fast.yaml", fast.string(), 2, "run_time_limit_s: 60\n");
  const auto r2 = runCcsim("sweep " + q(c2) + " --out " + q(dir.path() / "out2") + " --quiet");
  ASSERT_EQ(r2.exit_code, 0) << r2.err;
  EXPECT_EQ(ccsim::campaign::parseJson(readFile(dir.path() / "out2" / "campaign.json"))
                .find("outcomes")->find("ok")->asNumber(), 2);
  // Bad limits are refused with their line.
  for (const std::string bad : {"0", "-1", "1e7", "soon"}) {
    const auto cb = writeCampaign(dir, "bad.yaml", fast.string(), 1, "run_time_limit_s: " + bad + "\n");
    const auto rb = runCcsim("sweep " + q(cb) + " --check");
    EXPECT_EQ(rb.exit_code, 3) << bad << rb.err;
    EXPECT_NE(rb.err.find("run_time_limit_s: expected a wall-clock time"), std::string::npos) << rb.err;
  }
}

TEST(Sweep, OnlyAndRunOfTheEffectiveScenarioReproduceARun) {
  TempDir dir;
  const auto base = writeShortBase(dir);
  const auto c = writeCampaign(dir, "c.yaml", base.string(), 3);
  const auto out = dir.path() / "out";
  ASSERT_EQ(runCcsim("sweep " + q(c) + " --out " + q(out) + " --jobs 2 --quiet").exit_code, 0);
  const auto summary = summaryWithoutTiming(out / "runs/2/summary.json");
  // `ccsim run` of the run's written scenario.
  const auto again = dir.path() / "again";
  const auto r = runCcsim("run " + q(out / "runs/2/short.yaml") + " --out " + q(again) + " --no-render --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(summaryWithoutTiming(again / "summary.json"), summary);
  EXPECT_EQ(readFile(again / "summary.json").find("\"name\": \"short\""), readFile(out / "runs/2/summary.json").find("\"name\": \"short\""));
  // --only 2: the same run, alone.
  const auto only = dir.path() / "only";
  ASSERT_EQ(runCcsim("sweep " + q(c) + " --only 2 --out " + q(only) + " --quiet").exit_code, 0);
  EXPECT_EQ(summaryWithoutTiming(only / "runs/2/summary.json"), summary);
  EXPECT_EQ(readFile(only / "runs/2/short.yaml"), readFile(out / "runs/2/short.yaml"));
  EXPECT_TRUE(fs::exists(only / "runs/2/telemetry.csv"));
  EXPECT_EQ(runCcsim("sweep " + q(c) + " --only 3 --out " + q(dir.path() / "x")).exit_code, 2);
  // An existing output is refused without --force (exit 4), replaced with it.
  EXPECT_EQ(runCcsim("sweep " + q(c) + " --only 2 --out " + q(only) + " --quiet").exit_code, 4);
  EXPECT_EQ(runCcsim("sweep " + q(c) + " --only 2 --out " + q(only) + " --quiet --force").exit_code, 0);
  EXPECT_EQ(runCcsim("sweep " + q(c) + " --only 2 --out " + q(dir.path()) + " --quiet --force").exit_code, 4);
}

TEST(Sweep, EmitSlurmWritesAnArrayJobAndADependentMerge) {
  TempDir dir;
  const auto base = writeShortBase(dir);
  const auto c = writeCampaign(dir, "c.yaml", base.string(), 8);
  const auto out = dir.path() / "slurm";
  const auto r = runCcsim("sweep " + q(c) + " --emit slurm --shards 4 --jobs 2 --out " + q(out) + " --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string a = readFile(out / "sweep.sbatch"), s = readFile(out / "submit.sh"), m = readFile(out / "merge.sbatch");
  EXPECT_NE(a.find("#SBATCH --array=0-3"), std::string::npos) << a;
  EXPECT_NE(a.find("#SBATCH --cpus-per-task=2"), std::string::npos) << a;
  EXPECT_NE(a.find("--shard \"${SLURM_ARRAY_TASK_ID}/4\""), std::string::npos) << a;
  EXPECT_NE(s.find("--dependency=afterok:${array}"), std::string::npos) << s;
  EXPECT_NE(m.find("sweep-merge"), std::string::npos) << m;
  EXPECT_NE(m.find("/shards/3'"), std::string::npos) << m;
}

namespace {
// A shell word, quoted whatever it holds (the test's own quoting: q() does not escape a quote).
std::string shellWord(const std::string& s) {
  std::string out = "'";
  for (const char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}
}  // namespace

// Hostile output paths: quotes, $(), backticks, spaces, a component with a leading '-'. The emitted scripts quote
// every path, so submit.sh, run against a stand-in sbatch on PATH that records its arguments, runs nothing injected
// and hands sbatch the paths as they are. A control character (a newline would end the shell's line and Slurm's
// directive) is refused: exit 4, nothing written.
TEST(Sweep, EmitSlurmQuotesHostilePathsAndRefusesControlCharacters) {
  TempDir dir;
  const auto base = writeShortBase(dir);
  const auto c = writeCampaign(dir, "c.yaml", base.string(), 4);
  const auto out = dir.path() / "x" / "-q\"$(touch P1)\"`touch P2` 'sp ace' $HOME";
  std::filesystem::create_directories(out.parent_path());
  ASSERT_EQ(runCcsim("sweep " + q(c) + " --emit slurm --shards 2 --out " + shellWord(out.string()) + " --quiet").exit_code,
            0);
  for (const char* f : {"sweep.sbatch", "merge.sbatch", "submit.sh"})
    EXPECT_EQ(std::system(("bash -n " + shellWord((out / f).string())).c_str()), 0) << f;
  const auto bin = dir.path() / "bin";
  std::filesystem::create_directories(bin);
  dir.write("bin/sbatch", "#!/bin/sh\nfor a in \"$@\"; do printf '%s\\n' \"$a\"; done >> \"$SBATCH_LOG\"\necho 42\n");
  std::filesystem::permissions(bin / "sbatch", std::filesystem::perms::owner_all);
  const auto log = dir.path() / "sbatch.log", said = dir.path() / "said.txt";
  const std::string cmd = "cd " + shellWord(dir.path().string()) + " && PATH=" + shellWord(bin.string()) +
                          ":\"$PATH\" SBATCH_LOG=" + shellWord(log.string()) + " bash " +
                          shellWord((out / "submit.sh").string()) + " > " + shellWord(said.string());
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir.path()))
    EXPECT_TRUE(e.path().filename() != "P1" && e.path().filename() != "P2") << e.path();
  const std::string args = readFile(log);
  EXPECT_NE(args.find("--output=" + out.string() + "/logs/shard-%a.log\nsweep.sbatch\n"), std::string::npos) << args;
  EXPECT_NE(args.find("--output=" + out.string() + "/logs/merge.log\n--dependency=afterok:42\nmerge.sbatch\n"),
            std::string::npos)
      << args;
  EXPECT_NE(readFile(said).find("the result: " + out.string() + "/merged"), std::string::npos) << readFile(said);
  EXPECT_NE(readFile(out / "sweep.sbatch").find(shellWord(c.string())), std::string::npos);

  const auto newline = dir.path() / "a\nb";
  EXPECT_EQ(runCcsim("sweep " + q(c) + " --emit slurm --out " + shellWord(newline.string()) + " --quiet").exit_code, 4);
  EXPECT_FALSE(std::filesystem::exists(newline));
}

// --shards without --emit is a bad command line (it was silently ignored), and an array never has more tasks than
// the campaign has runs: a campaign of 2 runs emitted with the default 4 shards gets 2, so that no shard is empty
// and the merge finds every one.
TEST(Sweep, ShardsGoWithEmitAndNeverOutnumberTheRuns) {
  TempDir dir;
  const auto base = writeShortBase(dir);
  const auto c = writeCampaign(dir, "c.yaml", base.string(), 2);
  const auto bare = runCcsim("sweep " + q(c) + " --shards 3 --out " + q(dir.path() / "x") + " --quiet");
  EXPECT_EQ(bare.exit_code, 2) << bare.err;
  EXPECT_FALSE(fs::exists(dir.path() / "x"));
  const auto slurm = dir.path() / "slurm";
  ASSERT_EQ(runCcsim("sweep " + q(c) + " --emit slurm --out " + q(slurm) + " --quiet").exit_code, 0);
  EXPECT_NE(readFile(slurm / "sweep.sbatch").find("#SBATCH --array=0-1\n"), std::string::npos);
  const std::string m = readFile(slurm / "merge.sbatch");
  EXPECT_NE(m.find("/shards/1'"), std::string::npos) << m;
  EXPECT_EQ(m.find("/shards/2'"), std::string::npos) << m;
}

// A campaign is checked without running it: `sweep --check` and `ccsim validate CAMPAIGN.yaml` (which reported
// "base: unknown key") check the file and every run's scenario, print "valid campaign (N runs checked)", write nothing,
// and exit 3 naming the problem of a bad one.
TEST(Sweep, ACampaignIsCheckedWithoutRunningIt) {
  TempDir dir;
  const auto base = writeShortBase(dir);
  const auto c = writeCampaign(dir, "c.yaml", base.string(), 5);
  for (const std::string& cmd : {"sweep " + q(c) + " --check", "validate " + q(c)}) {
    const auto r = runCcsim(cmd);
    EXPECT_EQ(r.exit_code, 0) << cmd << r.err;
    EXPECT_NE(r.out.find("valid campaign (5 runs checked)"), std::string::npos) << r.out;
  }
  EXPECT_FALSE(fs::exists("out/c"));
  const auto bad = dir.write("bad.yaml", "base: " + base.string() +
                                             "\nruns: 2\ndispersions:\n  system.base.mass_kg: {uniform: {min: -5, max: 1}}\n");
  for (const std::string& cmd : {"sweep " + q(bad) + " --check", "validate " + q(bad)}) {
    const auto r = runCcsim(cmd);
    EXPECT_EQ(r.exit_code, 3) << cmd;
    EXPECT_NE(r.err.find("dispersions.system.base.mass_kg"), std::string::npos) << r.err;
  }
  EXPECT_EQ(runCcsim("sweep " + q(c) + " --check --force").exit_code, 2);
  int entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir.path())) ++entries;
  EXPECT_EQ(entries, 3);  // short.yaml, c.yaml, bad.yaml: nothing written
}

// --force replaces a directory an earlier --emit slurm wrote, and nothing else (a folder holding someone's work).
TEST(Sweep, EmitSlurmForceReplacesOnlyADirectoryItWrote) {
  TempDir dir;
  const auto base = writeShortBase(dir);
  const auto c = writeCampaign(dir, "c.yaml", base.string(), 4);
  const auto thesis = dir.path() / "thesis";
  dir.write("thesis/thesis.tex", "\\documentclass{article}\n");
  EXPECT_EQ(runCcsim("sweep " + q(c) + " --emit slurm --out " + q(thesis) + " --force --quiet").exit_code, 4);
  EXPECT_EQ(readFile(thesis / "thesis.tex"), "\\documentclass{article}\n");
  const auto slurm = dir.path() / "slurm";
  ASSERT_EQ(runCcsim("sweep " + q(c) + " --emit slurm --out " + q(slurm) + " --quiet").exit_code, 0);
  EXPECT_EQ(runCcsim("sweep " + q(c) + " --emit slurm --out " + q(slurm) + " --quiet").exit_code, 4);
  EXPECT_EQ(runCcsim("sweep " + q(c) + " --emit slurm --shards 2 --out " + q(slurm) + " --force --quiet").exit_code, 0);
  EXPECT_NE(readFile(slurm / "sweep.sbatch").find("#SBATCH --array=0-1"), std::string::npos);
}

// An edit of the base scenario between the shards (or before a --resume) would mix runs of two scenarios under one
// campaign: the merge refuses shards whose base differs from the base as it is now (exit 3), and --resume refuses a
// directory whose runs came from another base (exit 4).
TEST(Sweep, ResumeAndMergeRefuseAChangedBaseScenario) {
  TempDir dir;
  const auto base = writeShortBase(dir, "0.3");
  const auto c = writeCampaign(dir, "c.yaml", base.string(), 4);
  const auto s0 = dir.path() / "s0", s1 = dir.path() / "s1";
  ASSERT_EQ(runCcsim("sweep " + q(c) + " --shard 0/2 --out " + q(s0) + " --quiet").exit_code, 0);
  writeShortBase(dir, "0.4");
  ASSERT_EQ(runCcsim("sweep " + q(c) + " --shard 1/2 --out " + q(s1) + " --quiet").exit_code, 0);
  const auto merged = runCcsim("sweep-merge " + q(dir.path() / "m") + " " + q(s0) + " " + q(s1));
  EXPECT_EQ(merged.exit_code, 3) << merged.err;
  EXPECT_NE(merged.err.find("changed since " + s0.string()), std::string::npos) << merged.err;
  EXPECT_FALSE(fs::exists(dir.path() / "m"));
  const auto resumed = runCcsim("sweep " + q(c) + " --shard 0/2 --out " + q(s0) + " --resume --quiet");
  EXPECT_EQ(resumed.exit_code, 4) << resumed.err;
  EXPECT_NE(resumed.err.find("base scenario"), std::string::npos) << resumed.err;
  // With the base as s1 ran it, s1 resumes (nothing left to run).
  EXPECT_EQ(runCcsim("sweep " + q(c) + " --shard 1/2 --out " + q(s1) + " --resume --quiet").exit_code, 0);
}

namespace {
// The campaign's two shards, into s0 and s1.
void runTwoShards(const fs::path& campaign, const fs::path& s0, const fs::path& s1) {
  ASSERT_EQ(runCcsim("sweep " + q(campaign) + " --shard 0/2 --out " + q(s0) + " --quiet").exit_code, 0);
  ASSERT_EQ(runCcsim("sweep " + q(campaign) + " --shard 1/2 --out " + q(s1) + " --quiet").exit_code, 0);
}
}  // namespace

// Shards run on two machines that hold the campaign under other paths (two copies here, each with its base beside
// it) merge: their campaign.yaml differ only in the base's path. --campaign names the file on the merging machine;
// without it the first shard's recorded path is used, and where that is gone the message says so.
TEST(Sweep, ShardsFromMachinesWithOtherPathsMerge) {
  TempDir dir;
  const std::string base_text = "extends: " + sourcePath("scenarios/tests/smoke.yaml") +
                                "\nsimulation: {duration_s: 0.3}\ntrajectory: {duration_s: 0.3}\n";
  for (const char* m : {"machine_a", "machine_b"}) {
    dir.write(std::string(m) + "/short.yaml", base_text);
    writeCampaign(dir, std::string(m) + "/c.yaml", "short.yaml", 4);
  }
  const auto ca = dir.path() / "machine_a" / "c.yaml", cb = dir.path() / "machine_b" / "c.yaml";
  const auto s0 = dir.path() / "s0", s1 = dir.path() / "s1", whole = dir.path() / "whole";
  ASSERT_EQ(runCcsim("sweep " + q(ca) + " --shard 0/2 --out " + q(s0) + " --quiet").exit_code, 0);
  ASSERT_EQ(runCcsim("sweep " + q(cb) + " --shard 1/2 --out " + q(s1) + " --quiet").exit_code, 0);
  ASSERT_NE(readFile(s0 / "campaign.yaml"), readFile(s1 / "campaign.yaml"));  // the base's paths differ
  ASSERT_EQ(runCcsim("sweep " + q(ca) + " --out " + q(whole) + " --quiet").exit_code, 0);
  const auto r = runCcsim("sweep-merge --out " + q(dir.path() / "m") + " " + q(s0) + " " + q(s1) + " --campaign " +
                          q(ca) + " --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(csvWithoutTiming(dir.path() / "m" / "results.csv"), csvWithoutTiming(whole / "results.csv"));
  EXPECT_EQ(readFile(dir.path() / "m" / "campaign.yaml"), readFile(whole / "campaign.yaml"));  // this machine's paths
  // The first shard's recorded file gone (machine b's copy): named, with the way out.
  fs::remove_all(dir.path() / "machine_b");
  const auto gone = runCcsim("sweep-merge --out " + q(dir.path() / "n") + " " + q(s1) + " " + q(s0) + " --quiet");
  EXPECT_EQ(gone.exit_code, 3) << gone.err;
  EXPECT_NE(gone.err.find("--campaign"), std::string::npos) << gone.err;
  EXPECT_FALSE(fs::exists(dir.path() / "n"));
  // A shard of another campaign is still refused.
  const auto other = writeCampaign(dir, "other.yaml", (dir.path() / "machine_a" / "short.yaml").string(), 3);
  const auto s2 = dir.path() / "s2";
  ASSERT_EQ(runCcsim("sweep " + q(other) + " --shard 1/2 --out " + q(s2) + " --quiet").exit_code, 0);
  EXPECT_EQ(runCcsim("sweep-merge --out " + q(dir.path() / "o") + " " + q(s0) + " " + q(s2) + " --campaign " + q(ca) +
                     " --quiet").exit_code, 3);
}

// sweep-merge takes --out as every other command does (the positional OUT still works): both give the same merge.
TEST(Sweep, MergeTakesOutAsAnOption) {
  TempDir dir;
  const auto base = writeShortBase(dir);
  const auto c = writeCampaign(dir, "c.yaml", base.string(), 2);
  const auto s0 = dir.path() / "s0", s1 = dir.path() / "s1";
  ASSERT_NO_FATAL_FAILURE(runTwoShards(c, s0, s1));
  ASSERT_EQ(runCcsim("sweep-merge --out " + q(dir.path() / "a") + " " + q(s0) + " " + q(s1) + " --quiet").exit_code, 0);
  ASSERT_EQ(runCcsim("sweep-merge " + q(dir.path() / "b") + " " + q(s0) + " " + q(s1) + " --quiet").exit_code, 0);
  EXPECT_EQ(csvWithoutTiming(dir.path() / "a" / "results.csv"), csvWithoutTiming(dir.path() / "b" / "results.csv"));
  EXPECT_EQ(runCcsim("sweep-merge --out " + q(dir.path() / "c") + " --quiet").exit_code, 2);  // no shard
}

// sweep-merge never takes one of its shards as OUT (with --force it would replace it), and a sweep never replaces
// the directory that holds its own campaign file: exit 4, the inputs untouched.
TEST(Sweep, NeitherTheMergeNorASweepReplacesItsInput) {
  TempDir dir;
  const auto base = writeShortBase(dir);
  const auto c = writeCampaign(dir, "c.yaml", base.string(), 2);
  const auto s0 = dir.path() / "s0", s1 = dir.path() / "s1";
  ASSERT_NO_FATAL_FAILURE(runTwoShards(c, s0, s1));
  const std::string results = readFile(s0 / "results.csv");
  const auto merged = runCcsim("sweep-merge " + q(s0) + " " + q(s0) + " " + q(s1) + " --force");
  EXPECT_EQ(merged.exit_code, 4) << merged.err;
  EXPECT_EQ(readFile(s0 / "results.csv"), results);
  const auto inner = dir.path() / "campaigns";
  const auto c2 = writeCampaign(dir, "campaigns/c2.yaml", base.string(), 2);
  const auto swept = runCcsim("sweep " + q(c2) + " --out " + q(inner) + " --force --quiet");
  EXPECT_EQ(swept.exit_code, 4) << swept.err;
  EXPECT_TRUE(fs::is_regular_file(c2));
}

TEST(Sweep, APolarDispersionWritesBothElementsIntoEachRunsScenario) {
  TempDir dir;
  const auto base = writeShortBase(dir);
  const auto c = dir.write("polar.yaml", "base: " + base.string() + R"(
runs: 3
seed: 4
dispersions:
  system.target.velocity_mps: {polar: {radius: {min: 0, max: 0.003}, angle_deg: {min: 0, max: 360}}}
  simulation.seed: per_run
criteria: ["contact.losses == 0"]
)");
  const auto out = dir.path() / "out";
  const auto r = runCcsim("sweep " + q(c) + " --out " + q(out) + " --jobs 2 --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::istringstream in(readFile(out / "results.csv"));
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line.rfind("index,seed,system.target.velocity_mps.0,system.target.velocity_mps.1,"
                       "system.target.velocity_mps.radius,system.target.velocity_mps.angle_deg,simulation.seed,status,",
                       0),
            0u)
      << line;
  int rows = 0;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::istringstream cells(line);
    for (std::string s; std::getline(cells, s, ',');) f.push_back(s);
    ASSERT_GT(f.size(), 7u) << line;
    const long k = std::stol(f[0]);
    EXPECT_EQ(k, rows++);
    const double x = std::stod(f[2]), y = std::stod(f[3]), rad = std::stod(f[4]), a = std::stod(f[5]) * M_PI / 180;
    EXPECT_NEAR(x, rad * std::cos(a), 2e-15 * rad) << line;
    EXPECT_NEAR(y, rad * std::sin(a), 2e-15 * rad) << line;
    EXPECT_GE(rad, 0);
    EXPECT_LE(rad, 0.003);
    EXPECT_EQ(f[7], "ok") << line;
    // The run's effective scenario has both elements, as written in results.csv, in the target's velocity; and
    // its record lists the five values in the columns' order.
    const std::string yaml = readFile(out / "runs" / std::to_string(k) / "short.yaml");
    const auto target = yaml.find("\n  target:");
    ASSERT_NE(target, std::string::npos) << yaml;
    EXPECT_NE(yaml.find("    velocity_mps: [" + f[2] + ", " + f[3] + "]", target), std::string::npos) << yaml;
    const auto rec = ccsim::campaign::parseJson(readFile(out / "runs" / std::to_string(k) / "run.json"));
    const auto& values = rec.find("values")->items();
    ASSERT_EQ(values.size(), 5u);
    for (std::size_t i = 0; i < 5; ++i) EXPECT_EQ(values[i].asString(), f[2 + i]);
  }
  EXPECT_EQ(rows, 3);
  // The pass/fail scatter is over the radius and the angle (not the elements, not the seed).
  const std::string svg = readFile(out / "plots" / "pass_fail_scatter.svg");
  EXPECT_NE(svg.find("system.target.velocity_mps.radius"), std::string::npos);
  EXPECT_NE(svg.find("system.target.velocity_mps.angle_deg"), std::string::npos);
  // --resume of the complete directory reads the records back (five values each) and writes the same results.
  const std::string csv = csvWithoutTiming(out / "results.csv");
  const auto again = runCcsim("sweep " + q(c) + " --out " + q(out) + " --resume --quiet");
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(csvWithoutTiming(out / "results.csv"), csv);
}
