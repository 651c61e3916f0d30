// ccsim sweep / sweep-merge: the command lines of Monte-Carlo campaigns (engine/campaign does the work).
#include <charconv>
#include <cstdio>
#include <string>
#include <vector>

#include "ccsim/campaign/sweep.hpp"
#include "failure.hpp"
#include "sweep_commands.hpp"

namespace {

constexpr const char* kSweepHelp = R"(usage: ccsim sweep CAMPAIGN.yaml [--out DIR] [--jobs N] [--shard I/N] [--only K] [--resume] [--force] [--quiet] [--check]
       ccsim sweep CAMPAIGN.yaml --emit slurm [--shards N] [--jobs N] [--out DIR] [--force]

Runs a Monte-Carlo campaign: the base scenario with its dispersed keys drawn for each run k from (campaign seed, k),
each run a `ccsim run --no-render` child process, and writes into DIR (default out/<campaign name>):
  results.csv     one row per run: index, seed, dispersed values, status, pass/fail per criterion, every metric
  campaign.json   success rate with its Wilson 95 % interval, statistics and percentiles of every metric, worst runs
  plots/          SVG histograms and CDFs, the pass/fail scatter over the two dispersions most tied to failure
  runs/K/         each run's scenario, summary.json and run.json; the worst runs keep their telemetry
The directory is written under a temporary name and renamed when complete (docs/campaigns.md).

options:
  --out DIR          output directory
  --jobs N           runs at once (default 1)
  --shard I/N        only the runs k with k % N == I (0 <= I < N); merge the shards with ccsim sweep-merge
  --only K           only run K (into out/<campaign>-run-K by default), its telemetry kept
  --resume           continue the interrupted (or complete) campaign in DIR: recorded runs are kept
  --force            replace DIR if it is a campaign directory of an earlier sweep
  --quiet            no progress on stderr
  --check            check the campaign file and every selected run's scenario, run nothing, write nothing
                     (exit 0 valid, 3 not; `ccsim validate CAMPAIGN.yaml` does the same)
  --emit slurm       write a Slurm array job (sweep.sbatch, merge.sbatch, submit.sh) into DIR instead of running
  --shards N         with --emit slurm: the number of array tasks (default 4; at most the runs)

exit codes: 0 the campaign completed (whatever its runs' outcomes: see campaign.json), 1 an I/O failure,
            2 bad command line, 3 invalid campaign file (or a run's scenario), 4 output path refused,
            130 / 143 / 129 interrupted (DIR is left resumable with --resume)
)";

constexpr const char* kMergeHelp = R"(usage: ccsim sweep-merge --out OUT DIR... [--campaign FILE] [--force] [--quiet]
       ccsim sweep-merge OUT DIR... [--campaign FILE] [--force] [--quiet]

Merges the shard directories DIR... (complete `ccsim sweep --shard I/N` outputs of one campaign that together hold
every run once) into OUT: results.csv and campaign.json as one `ccsim sweep` of the whole campaign writes them
(but for the timing columns and campaign.json's "execution"). Shards may come from machines that hold the campaign
under other paths: --campaign names the campaign file on this machine (default: the path the first shard recorded).
exit codes: 0 merged, 1 I/O failure, 2 bad command line, 3 the shards do not make one campaign, 4 OUT refused
)";

int usage(const std::string& message, const char* help) {
  std::fprintf(stderr, "ccsim: %s\n\n%s", message.c_str(), help);
  return kUsage;
}

bool parseInt(const std::string& s, long& out) {
  const auto r = std::from_chars(s.data(), s.data() + s.size(), out);
  return !s.empty() && r.ec == std::errc() && r.ptr == s.data() + s.size();
}

}  // namespace

namespace {

// `ccsim sweep`'s command line.
struct SweepArgs {
  ccsim::campaign::SweepOptions o;
  std::string emit;
  long shards_to_emit = 4;
  bool shards_given = false;
  bool shard_given = false;
};

// Returns -1 to go on, else the exit code to stop with.
int parseSweepArgs(int argc, char** argv, SweepArgs& args) {
  auto& o = args.o;
  auto& emit = args.emit;
  auto& shards_to_emit = args.shards_to_emit;
  auto& shards_given = args.shards_given;
  auto& shard_given = args.shard_given;
  for (int i = 2; i < argc; ++i) {
    const std::string arg = argv[i];
    auto value = [&](const std::string& name, std::string& v) {
      if (arg.rfind(name + "=", 0) == 0) {
        v = arg.substr(name.size() + 1);
        return true;
      }
      if (arg != name) return false;
      if (i + 1 >= argc) {
        v = "\x01";
        return true;
      }
      v = argv[++i];
      return true;
    };
    std::string v;
    if (arg == "--help" || arg == "-h") {
      std::fputs(kSweepHelp, stdout);
      return kOk;
    } else if (value("--out", v)) {
      if (v.empty() || v == "\x01") return usage("--out needs a directory", kSweepHelp);
      o.out = v;
    } else if (value("--jobs", v)) {
      long n = 0;
      if (!parseInt(v, n) || n < 1 || n > 1024) return usage("--jobs needs a number from 1 to 1024", kSweepHelp);
      o.jobs = static_cast<int>(n);
    } else if (value("--shard", v)) {
      const auto slash = v.find('/');
      long a = 0, b = 0;
      if (slash == std::string::npos || !parseInt(v.substr(0, slash), a) || !parseInt(v.substr(slash + 1), b) || b < 1 ||
          b > 100000 || a < 0 || a >= b)
        return usage("--shard needs I/N with 0 <= I < N, got '" + v + "'", kSweepHelp);
      o.shard = static_cast<int>(a);
      o.shards = static_cast<int>(b);
      shard_given = true;
    } else if (value("--only", v)) {
      long k = 0;
      if (!parseInt(v, k) || k < 0) return usage("--only needs a run index (0, 1, ...), got '" + v + "'", kSweepHelp);
      o.only = k;
    } else if (value("--emit", v)) {
      if (v != "slurm") return usage("--emit knows only 'slurm'", kSweepHelp);
      emit = v;
    } else if (value("--shards", v)) {
      if (!parseInt(v, shards_to_emit) || shards_to_emit < 1 || shards_to_emit > 100000)
        return usage("--shards needs a number from 1 to 100000", kSweepHelp);
      shards_given = true;
    } else if (arg == "--check") {
      o.check_only = true;
    } else if (arg == "--resume") {
      o.resume = true;
    } else if (arg == "--force") {
      o.force = true;
    } else if (arg == "--quiet") {
      o.quiet = true;
    } else if (!arg.empty() && arg[0] == '-') {
      return usage("unknown option '" + arg + "'", kSweepHelp);
    } else if (o.campaign.empty()) {
      o.campaign = arg;
    } else {
      return usage("unexpected argument '" + arg + "'", kSweepHelp);
    }
  }
  return -1;
}

// The options that exclude each other; -1 when they agree.
int checkSweepArgs(const SweepArgs& a) {
  const auto& o = a.o;
  const auto& emit = a.emit;
  const bool shards_given = a.shards_given, shard_given = a.shard_given;
  if (o.campaign.empty()) return usage("missing CAMPAIGN", kSweepHelp);
  if (o.only >= 0 && shard_given) return usage("--only and --shard exclude each other", kSweepHelp);
  if (o.resume && o.force) return usage("--resume and --force exclude each other", kSweepHelp);
  if (o.check_only && (o.resume || o.force || !emit.empty()))
    return usage("--check runs nothing: it takes no --resume, --force or --emit", kSweepHelp);
  if (shards_given && emit.empty())
    return usage("--shards goes with --emit slurm (one machine's share is --shard I/N)", kSweepHelp);
  if (!emit.empty() && (shard_given || o.only >= 0 || o.resume))
    return usage("--emit slurm takes --shards, not --shard/--only/--resume", kSweepHelp);
  return -1;
}

int emitSlurmScripts(const SweepArgs& a) {
  const auto& o = a.o;
  try {
    const auto r = ccsim::campaign::emitSlurm(o, static_cast<int>(a.shards_to_emit));
    if (!o.quiet)
      std::fprintf(stderr, "ccsim: wrote %s/{sweep.sbatch,merge.sbatch,submit.sh}: %zu shards of %zu runs; submit with %s/submit.sh\n",
                   r.dir.c_str(), r.shards, r.runs, r.dir.c_str());
  } catch (...) {
    return failure(std::current_exception(), o.quiet);
  }
  return kOk;
}

int runSweep(const ccsim::campaign::SweepOptions& o) {
  try {
    const auto r = ccsim::campaign::sweep(o);
    if (o.check_only) {
      std::printf("%s: valid campaign (%zu run%s checked)\n", o.campaign.c_str(), r.runs, r.runs == 1 ? "" : "s");
      return kOk;
    }
    if (!o.quiet)
      std::fprintf(stderr, "ccsim: %zu runs, %ld passed (%.1f %%, Wilson 95 %% [%.1f, %.1f] %%) in %s; wrote %s\n", r.runs,
                   r.passed, r.runs == 0 ? 0.0 : 100.0 * static_cast<double>(r.passed) / static_cast<double>(r.runs),
                   100 * r.wilson.lo, 100 * r.wilson.hi, ccsim::campaign::formatDuration(r.wall_s).c_str(),
                   r.dir.c_str());
  } catch (...) {
    return failure(std::current_exception(), o.quiet);
  }
  return kOk;
}

}  // namespace

int cmdSweep(int argc, char** argv) {
  SweepArgs a;
  if (const int rc = parseSweepArgs(argc, argv, a); rc >= 0) return rc;
  if (const int rc = checkSweepArgs(a); rc >= 0) return rc;
  return a.emit.empty() ? runSweep(a.o) : emitSlurmScripts(a);
}
int cmdSweepMerge(int argc, char** argv) {
  std::vector<std::filesystem::path> positional;
  std::filesystem::path out, campaign;
  bool force = false, quiet = false, out_given = false;
  for (int i = 2; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--help" || arg == "-h") {
      std::fputs(kMergeHelp, stdout);
      return kOk;
    } else if (arg == "--out" || arg.rfind("--out=", 0) == 0) {
      const std::string v = arg == "--out" ? (i + 1 < argc ? argv[++i] : "") : arg.substr(6);
      if (v.empty()) return usage("--out needs a directory", kMergeHelp);
      if (out_given) return usage("--out given twice", kMergeHelp);
      out = v;
      out_given = true;
    } else if (arg == "--campaign" || arg.rfind("--campaign=", 0) == 0) {
      const std::string v = arg == "--campaign" ? (i + 1 < argc ? argv[++i] : "") : arg.substr(11);
      if (v.empty()) return usage("--campaign needs the campaign file", kMergeHelp);
      campaign = v;
    } else if (arg == "--force") {
      force = true;
    } else if (arg == "--quiet") {
      quiet = true;
    } else if (!arg.empty() && arg[0] == '-') {
      return usage("unknown option '" + arg + "'", kMergeHelp);
    } else {
      positional.push_back(arg);
    }
  }
  // `--out OUT DIR...`, as every other command writes, or the positional `OUT DIR...`.
  std::vector<std::filesystem::path> dirs = positional;
  if (!out_given) {
    if (positional.empty()) return usage("missing OUT", kMergeHelp);
    out = positional.front();
    dirs.erase(dirs.begin());
  }
  if (dirs.empty()) return usage("missing the shard directories", kMergeHelp);
  try {
    const auto r = ccsim::campaign::sweepMerge(out, dirs, force, campaign);
    if (!quiet)
      std::fprintf(stderr, "ccsim: merged %zu shards, %zu runs, %ld passed; wrote %s\n", r.shards, r.runs, r.passed,
                   r.dir.c_str());
  } catch (...) {
    return failure(std::current_exception(), quiet);
  }
  return kOk;
}
