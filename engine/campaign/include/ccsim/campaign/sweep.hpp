#pragma once
// `ccsim sweep` and `ccsim sweep-merge`: run a campaign's runs as child processes of the ccsim executable, record
// them, aggregate; merge shard directories; emit a Slurm array job (docs/campaigns.md). Each function prints its
// own messages and returns the exit code (0 done, 2 bad command line, 3 invalid campaign, 4 output path refused,
// 1 an I/O failure, 128 + N interrupted by signal N).
#include <filesystem>
#include <string>
#include <vector>

namespace ccsim::campaign {

enum Exit : int { kOk = 0, kRuntime = 1, kUsage = 2, kInvalid = 3, kOutputDir = 4 };

struct SweepOptions {
  std::string campaign;             // the campaign file
  std::filesystem::path out;        // empty: out/<campaign name>[-shard-I-of-N | -run-K]
  int jobs = 1;
  int shard = 0, shards = 1;        // run only k with k % shards == shard
  long only = -1;                   // run only this run
  bool resume = false, force = false, quiet = false;
  std::string exe = "/proc/self/exe";  // the ccsim executable the runs use
};
int sweep(const SweepOptions& o);

// Merges shard directories (complete, of the same campaign, together every run once) into `out`.
int sweepMerge(const std::filesystem::path& out, const std::vector<std::filesystem::path>& shards, bool force,
               bool quiet);

// Writes a Slurm array job for the campaign into `out`: sweep.sbatch (one array task per shard), merge.sbatch and
// submit.sh (submits both, the merge with --dependency=afterok on the array).
int emitSlurm(const SweepOptions& o, int shards);

// The campaign output directory checks: `dir` holds campaign.yaml and state.json.
bool isCampaignDir(const std::filesystem::path& dir);

}  // namespace ccsim::campaign
