#pragma once
// `ccsim sweep` and `ccsim sweep-merge`: run a campaign's runs as child processes of the ccsim executable, record
// them, aggregate; merge shard directories; emit a Slurm array job (docs/campaigns.md). Progress goes to stderr
// (unless quiet); a failure throws: CampaignError, SweepInterrupted (errors.hpp), outputs::OutputDirError for the output
// directory, anything else an I/O failure.
#include <filesystem>
#include <string>
#include <vector>

#include "ccsim/campaign/errors.hpp"
#include "ccsim/campaign/stats.hpp"

namespace ccsim::campaign {

struct SweepOptions {
  std::string campaign;             // the campaign file
  std::filesystem::path out;        // empty: out/<campaign name>[-shard-I-of-N | -run-K]
  int jobs = 1;
  int shard = 0, shards = 1;        // run only k with k % shards == shard
  long only = -1;                   // run only this run
  bool resume = false, force = false, quiet = false;
  bool check_only = false;          // --check: the campaign and every selected run's scenario checked, nothing written
  std::string exe = "/proc/self/exe";  // the ccsim executable the runs use
};
// What a completed sweep or merge wrote.
struct SweepReport {
  std::filesystem::path dir;  // the campaign directory, in place
  std::size_t runs = 0;       // runs recorded
  long passed = 0;            // runs that met every criterion
  Interval wilson;            // the success rate's Wilson 95 % interval
  double wall_s = 0;          // this session's wall time
  std::size_t shards = 0;     // sweepMerge: the shards merged; emitSlurm: the array's tasks
};
SweepReport sweep(const SweepOptions& o);

// Merges shard directories (complete, of the same campaign, together every run once) into `out`.
// `campaign`: the campaign file on this machine (empty: the path the first shard recorded). Shards from machines
// that hold the campaign under other paths merge: they are compared without their base's path.
SweepReport sweepMerge(const std::filesystem::path& out, const std::vector<std::filesystem::path>& shards, bool force,
                       const std::filesystem::path& campaign = {});

// Writes a Slurm array job for the campaign into `out`: sweep.sbatch (one array task per shard), merge.sbatch and
// submit.sh (submits both, the merge with --dependency=afterok on the array), in at most as many shards as the
// campaign has runs (an empty shard would leave nothing to merge). The report: the directory, the campaign's runs and
// the shards written.
SweepReport emitSlurm(const SweepOptions& o, int shards);

// A campaign file's shape (a map with `base` and `runs` and no `system`): what `ccsim validate` checks as a campaign.
bool looksLikeCampaign(const std::string& path);

// A wall time for people: "42s", "3m05s", "1h02m" ("?" when not finite or negative).
std::string formatDuration(double s);

// The campaign output directory checks: `dir` holds campaign.yaml and state.json.
bool isCampaignDir(const std::filesystem::path& dir);

}  // namespace ccsim::campaign
