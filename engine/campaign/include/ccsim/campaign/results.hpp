#pragma once
// A campaign's results: one record per run (runs/K/run.json and summary.json), results.csv, campaign.json, the
// plots, and which runs are kept whole (docs/campaigns.md, "Outputs").
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "ccsim/campaign/campaign.hpp"
#include "ccsim/campaign/file_json.hpp"
#include "ccsim/outputs/output_dir.hpp"

namespace ccsim::campaign {

using outputs::writeFileAtomic;  // the campaign's files are replaced whole, never seen half written

struct RunRecord {
  long index = 0;
  std::vector<std::string> values;  // the dispersed values, as written into the run's scenario
  std::string seed;                 // the run's simulation.seed
  std::string status;               // ok, diverged, error, killed
  int exit_code = 0;                // of `ccsim run` (128 + N: killed by signal N)
  double wall_s = 0;                // the child's wall-clock time
  std::string message;              // the last line the run printed when it failed
  std::map<std::string, Json> summary;  // flattened summary.json (empty when the run did not finish)
  std::vector<bool> criteria;       // pass per criterion
  bool passed = false;              // finished (exit 0) and every criterion passed
};

// "runs/K" of a campaign directory.
std::filesystem::path runDir(const std::filesystem::path& campaign_dir, long k);
// The run's scenario file in its directory: runs/K/<base scenario's stem>.yaml (so that scenario.name is the base's).
std::filesystem::path runScenarioPath(const Campaign& c, const std::filesystem::path& campaign_dir, long k);

// Evaluates the criteria into rec.criteria and rec.passed.
void judge(const Campaign& c, RunRecord& rec);
// Writes runs/K/run.json (atomically: a temporary file renamed). Throws std::runtime_error.
void writeRunRecord(const std::filesystem::path& dir, const RunRecord& rec);
// Reads runs/K/run.json and summary.json; empty when the run is not recorded (no run.json). Throws
// std::runtime_error for a malformed file.
std::optional<RunRecord> readRunRecord(const Campaign& c, const std::filesystem::path& campaign_dir, long k);

// Column names that hold wall-clock times (they differ run to run): the last columns of results.csv.
const std::vector<std::string>& timingColumns();

struct Execution {
  Json info = Json::object();  // campaign.json's "execution" object: wall-clock times, jobs, shards
};

// Writes results.csv, campaign.json and plots/ into `dir` for `records` (sorted by index), and deletes the
// telemetry of the runs not kept whole. `selection` is "all", "shard I/N" or "only K".
void writeResults(const Campaign& c, const std::filesystem::path& dir, std::vector<RunRecord>& records,
                  const std::string& selection, const Execution& execution);

}  // namespace ccsim::campaign
