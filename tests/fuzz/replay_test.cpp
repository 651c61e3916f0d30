// Replays the fuzzer's kept corpus and every reproducer (tests/fuzz/corpus/<target>/*) and the committed seeds
// (tests/fuzz/seeds/<target>/*: a real run's telemetry.csv and log.h5) through the same paths as the fuzz targets:
// each must end in success or the path's own refusal, never another exception, within a time bound. Built with the
// normal build; the fuzzer itself is scripts/fuzz.sh (clang only).
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>

#include "fuzz_paths.hpp"
#include "fuzz_readers.hpp"

namespace {

namespace fs = std::filesystem;
constexpr double kMaxSecondsPerInput = 10.0;

template <class Run>
void replayDir(const std::string& sub, Run run, const std::string& kind = "corpus") {
  const fs::path dir = fs::path(CCSIM_TEST_DATA_DIR) / kind / sub;
  ASSERT_TRUE(fs::is_directory(dir)) << dir;
  int n = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    std::ifstream in(e.path(), std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const auto t0 = std::chrono::steady_clock::now();
    const ccsim::fuzz::Result r = run(bytes);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_NE(r.outcome, ccsim::fuzz::Outcome::Other) << e.path() << ": " << r.what;
    EXPECT_LT(s, kMaxSecondsPerInput) << e.path();
    ++n;
  }
  EXPECT_GT(n, 0) << dir;
}

TEST(FuzzReplay, ScenarioCorpus) {
  replayDir("scenario", [](const std::string& b) { return ccsim::fuzz::runScenario(b, CCSIM_SOURCE_DIR); });
}

TEST(FuzzReplay, CampaignCorpus) {
  replayDir("campaign", [](const std::string& b) { return ccsim::fuzz::runCampaign(b, CCSIM_SOURCE_DIR); });
}

TEST(FuzzReplay, UrdfCorpus) {
  replayDir("urdf", [](const std::string& b) { return ccsim::fuzz::runUrdf(b, CCSIM_SOURCE_DIR); });
}

// The readers' corpora: success or the reader's own refusal (fuzz_readers.hpp names each reader's).
template <class Run>
void replayReaderDir(const std::string& sub, Run run, const std::string& kind = "corpus") {
  replayDir(
      sub,
      [&](const std::string& b) {
        const ccsim::fuzz::ReadResult r = run(b);
        return ccsim::fuzz::Result{r.ok ? ccsim::fuzz::Outcome::Ok : ccsim::fuzz::Outcome::Other, r.what};
      },
      kind);
}

TEST(FuzzReplay, TelemetryCorpusAndSeeds) {
  const auto run = [](const std::string& b) { return ccsim::fuzz::runTelemetry(b); };
  replayReaderDir("telemetry", run);
  replayReaderDir("telemetry", run, "seeds");
}

TEST(FuzzReplay, TolerancesCorpus) {
  replayReaderDir("tolerances", [](const std::string& b) { return ccsim::fuzz::runTolerances(b); });
}

TEST(FuzzReplay, LogCorpusAndSeeds) {
  const auto run = [](const std::string& b) { return ccsim::fuzz::runLog(b, false); };  // as render reads
  replayReaderDir("log", run);
  replayReaderDir("log", run, "seeds");
}

// The seeds are read, not refused: the replay of the log and the telemetry reaches past the readers' checks.
TEST(FuzzReplay, TheSeedsAreReadWhole) {
  const fs::path seeds = fs::path(CCSIM_TEST_DATA_DIR) / "seeds";
  for (const auto& e : fs::directory_iterator(seeds / "log")) {
    const ccsim::log::RunLog run = ccsim::log::readLog(e.path());
    EXPECT_GT(run.frames.size(), 1u) << e.path();
  }
  for (const auto& e : fs::directory_iterator(seeds / "telemetry")) {
    std::ifstream in(e.path(), std::ios::binary);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_GT(ccsim::compare::parseTelemetry(text, e.path().string()).rows.size(), 1u) << e.path();
  }
}

TEST(FuzzReplay, JsonCorpus) { replayReaderDir("json", [](const std::string& b) { return ccsim::fuzz::runJson(b); }); }

TEST(FuzzReplay, PngCorpus) { replayReaderDir("png", [](const std::string& b) { return ccsim::fuzz::runPng(b); }); }

TEST(FuzzReplay, InspectCorpus) {
  replayDir("inspect", [](const std::string& b) { return ccsim::fuzz::runInspect(b, CCSIM_SOURCE_DIR); });
}

}  // namespace
