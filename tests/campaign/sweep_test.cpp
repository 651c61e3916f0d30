// `ccsim sweep` end to end through the real executable, with a few very short runs.
#include <gtest/gtest.h>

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
