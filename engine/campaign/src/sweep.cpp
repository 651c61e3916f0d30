#include "ccsim/campaign/sweep.hpp"
#include "ccsim/log/run_log.hpp"

#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>

#include "ccsim/campaign/campaign.hpp"
#include "ccsim/campaign/pool.hpp"
#include "ccsim/campaign/results.hpp"
#include "ccsim/campaign/stats.hpp"
#include "ccsim/outputs/output_dir.hpp"

namespace ccsim::campaign {
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

std::string lastLine(const std::string& text) {
  std::string line, last;
  std::istringstream in(text);
  while (std::getline(in, line)) {
    if (const auto cr = line.rfind('\r'); cr != std::string::npos) line = line.substr(cr + 1);
    if (line.find_first_not_of(" \t") != std::string::npos) last = line;
  }
  return last;
}

}  // namespace

std::string formatDuration(double s) {
  if (!std::isfinite(s) || s < 0) return "?";
  const long t = std::lround(s);
  char buf[32];
  if (t >= 3600) std::snprintf(buf, sizeof buf, "%ldh%02ldm", t / 3600, t / 60 % 60);
  else if (t >= 60) std::snprintf(buf, sizeof buf, "%ldm%02lds", t / 60, t % 60);
  else std::snprintf(buf, sizeof buf, "%lds", t);
  return buf;
}

namespace {

std::string stateJson(const Campaign& c, const std::string& selection, bool complete) {
  Json j = Json::object();
  j.set("campaign_sha256", Json::string(log::sha256Hex(c.composed)));
  j.set("selection", Json::string(selection));
  j.set("complete", Json::boolean(complete));
  return j.dump(kFileJson);
}

}  // namespace

bool looksLikeCampaign(const std::string& path) {
  try {
    const scenario::Node root = scenario::parseYamlFile(path);
    return root.isMap() && root.find("base") != nullptr && root.find("runs") != nullptr && root.find("system") == nullptr;
  } catch (const std::exception&) {
    return false;  // not readable as YAML: the scenario reader says why
  }
}

bool isCampaignDir(const fs::path& dir) {
  std::error_code ec;
  return fs::symlink_status(dir, ec).type() == fs::file_type::directory &&
         fs::is_regular_file(dir / "campaign.yaml", ec) && fs::is_regular_file(dir / "state.json", ec);
}

namespace {

// The runs a sweep makes (--only, --shard or all) and how state.json names that selection.
struct Selection {
  std::vector<long> runs;
  std::string name = "all";
};

Selection select(const Campaign& c, const SweepOptions& o) {
  Selection sel;
  if (o.only >= 0) {
    if (o.only >= c.runs)
      throw CampaignError(CampaignError::Kind::Usage, "--only " + std::to_string(o.only) + ": the campaign has runs 0 to " +
                                                          std::to_string(c.runs - 1));
    sel.runs.push_back(o.only);
    sel.name = "only " + std::to_string(o.only);
  } else {
    for (long k = o.shard; k < c.runs; k += o.shards) sel.runs.push_back(k);
    if (o.shards > 1) sel.name = "shard " + std::to_string(o.shard) + "/" + std::to_string(o.shards);
  }
  return sel;
}

// Every run's scenario, checked before anything starts. Only the drawn values are kept (a run's scenario text is made
// again when it starts: the draws are deterministic), so memory stays bounded for a large campaign; a long check says
// what it is doing.
std::map<long, RunInputs> checkRuns(const Campaign& c, const std::vector<long>& selected, bool quiet) {
  std::map<long, RunInputs> inputs;
  try {
    const bool tty = ::isatty(STDERR_FILENO) != 0;
    auto last = Clock::now();
    std::size_t checked = 0;
    for (const long k : selected) {
      RunInputs in = runInputs(c, k);
      std::string().swap(in.yaml);  // its memory too (assigning an empty string keeps the capacity)
      inputs[k] = std::move(in);
      ++checked;
      if (!quiet && Clock::now() - last > std::chrono::seconds(2)) {
        last = Clock::now();
        std::fprintf(stderr, "%ssweep: checking the runs' scenarios: %zu/%zu%s", tty ? "\r" : "", checked,
                     selected.size(), tty ? "   " : "\n");
        std::fflush(stderr);
      }
    }
  } catch (const scenario::ScenarioError& e) {
    throw CampaignError(CampaignError::Kind::Invalid,
                        "invalid campaign: a run's scenario is invalid (" + problems(e.messages().size()) + ")",
                        e.messages());
  }
  return inputs;
}

fs::path outDir(const Campaign& c, const SweepOptions& o) {
  if (!o.out.empty()) return o.out;
  std::string name = c.name;
  if (o.only >= 0) name += "-run-" + std::to_string(o.only);
  else if (o.shards > 1) name += "-shard-" + std::to_string(o.shard) + "-of-" + std::to_string(o.shards);
  return fs::path("out") / name;
}

// --resume: the directory must hold this campaign, drawn from this base, for this selection.
void checkResumable(const Campaign& c, const SweepOptions& o, const fs::path& final_dir, const std::string& selection) {
  if (!isCampaignDir(final_dir))
    throw outputs::OutputDirError("--resume: " + final_dir.string() + " is not a campaign directory (campaign.yaml, state.json)");
  if (outputs::readTextFile(final_dir / "campaign.yaml") != c.composed)
    throw outputs::OutputDirError("--resume: " + final_dir.string() + " holds another campaign (its campaign.yaml differs from " +
                              o.campaign + " as composed now)");
  // The base scenario (and all it extends) as it is now must be the one the recorded runs were drawn from.
  std::error_code bec;
  if (!fs::is_regular_file(final_dir / "base.yaml", bec) ||
      outputs::readTextFile(final_dir / "base.yaml") != c.base_effective_yaml)
    throw outputs::OutputDirError("--resume: the base scenario " + c.base_path +
                              " (or a file it extends) changed since " + final_dir.string() +
                              " ran (its base.yaml differs from the base as composed now)");
  const Json state = parseJson(outputs::readTextFile(final_dir / "state.json"));
  if (state.find("selection") == nullptr || state.find("selection")->asString() != selection)
    throw outputs::OutputDirError("--resume: " + final_dir.string() + " ran the selection '" +
                              (state.find("selection") ? state.find("selection")->asString() : "?") + "', not '" +
                              selection + "'");
}

// The campaign's staging directory: a fresh one, or with --resume one that carries the runs already recorded (their
// records into `records`).
std::unique_ptr<outputs::StagedOutputDir> openCampaignDir(const Campaign& c, const SweepOptions& o, const fs::path& final_dir,
                                                      const Selection& sel, std::map<long, RunRecord>& records) {
  std::error_code ec;
  const bool exists = fs::symlink_status(final_dir, ec).type() != fs::file_type::not_found;
  std::unique_ptr<outputs::StagedOutputDir> out;
  try {
    outputs::refuseInputAsOutput(final_dir, {fs::path(o.campaign), fs::path(c.base_path)}, "--out");
    if (o.resume) {
      checkResumable(c, o, final_dir, sel.name);
      out = std::make_unique<outputs::StagedOutputDir>(final_dir, true, outputs::Replace::kAnyDirectory);
      for (const long k : sel.runs) {
        if (auto r = readRunRecord(c, final_dir, k)) {
          outputs::linkOrCopyFiles(runDir(final_dir, k), runDir(out->staging(), k));
          records[k] = *r;
        }
      }
    } else {
      if (exists && o.force && !isCampaignDir(final_dir))
        throw outputs::OutputDirError("output path " + final_dir.string() +
                                  " is not a campaign directory: --force replaces only one a ccsim sweep wrote");
      out = std::make_unique<outputs::StagedOutputDir>(final_dir, o.force, outputs::Replace::kAnyDirectory);
    }
  } catch (const outputs::OutputDirError&) {
    throw;
  } catch (const std::exception& e) {  // an unreadable campaign directory to resume, or one that cannot be made
    throw outputs::OutputDirError(e.what());
  }
  return out;
}

// A finished `ccsim run` child: its record from its exit, its log and its summary.json, judged; its files moved from
// the run's sim/ into its directory.
RunRecord recordRun(const Campaign& c, const fs::path& rd, const ChildEnd& end, const RunInputs& in) {
  std::error_code ec;
  RunRecord r;
  r.index = end.tag;
  r.values = in.values;
  r.seed = in.seed;
  r.exit_code = end.exit_code;
  r.wall_s = end.wall_s;
  // The run's output; a run killed before it opened its log.txt has none (a log that is there but unreadable is an
  // error).
  const std::string log = fs::exists(fs::symlink_status(rd / "log.txt", ec)) ? outputs::readTextFile(rd / "log.txt") : "";
  if (end.timed_out) {  // stopped past run_time_limit_s, whatever it exited with then
    r.status = "timeout";
    r.message = "stopped after run_time_limit_s = " + formatNumber(c.run_time_limit_s) + " s of wall-clock time";
    r.exit_code = end.exit_code == 0 ? 143 : end.exit_code;
  } else if (end.exit_code == 0) {
    r.status = "ok";
  } else {
    r.message = lastLine(log);
    r.status = end.signal != 0 ? "killed" : log.find("diverged") != std::string::npos ? "diverged" : "error";
  }
  for (const char* f : {"summary.json", "telemetry.csv"}) {
    if (fs::exists(rd / "sim" / f, ec)) fs::rename(rd / "sim" / f, rd / f, ec);
  }
  fs::remove_all(rd / "sim", ec);
  if (log.empty()) fs::remove(rd / "log.txt", ec);
  if (fs::is_regular_file(rd / "summary.json", ec)) r.summary = flatten(parseJson(outputs::readTextFile(rd / "summary.json")));
  judge(c, r);
  writeRunRecord(rd, r);
  return r;
}

// A run stopped at its time limit gets this long to remove its staging directory before it is killed.
constexpr double kTimeoutGrace_s = 5.0;

// The pending runs through a pool of `ccsim run` children, each recorded as it ends, with a progress line; a signal
// stops the pool (each child removes its own staging directory) and is what it returns (0: every run ended).
class SweepPass {
 public:
  SweepPass(const Campaign& c, const SweepOptions& o, const fs::path& dir, const Selection& sel,
            const std::map<long, RunInputs>& inputs, std::map<long, RunRecord>& records)
      : c_(c), o_(o), dir_(dir), sel_(sel), inputs_(inputs), records_(records) {
    for (const long k : sel.runs)
      if (records.count(k) == 0) pending_.push_back(k);
    for (const auto& [k, r] : records) failures_ += !r.passed;
    jobs_ = std::max(1, std::min<int>(o.jobs, static_cast<int>(std::max<std::size_t>(pending_.size(), 1))));
  }

  int run() {
    ProcessPool pool(jobs_);
    try {
      for (;;) {
        if (const int sig = outputs::interruptSignal(); sig != 0 && stop_signal_ == 0) {
          stop_signal_ = sig;
          pool.signalAll(SIGTERM);  // each run removes its own staging directory and exits
        }
        if (pool.running() == 0 && (stop_signal_ != 0 || next_ >= pending_.size())) break;
        while (stop_signal_ == 0 && !pool.full() && next_ < pending_.size()) start(pool, pending_[next_++]);
        progress(pool, false);
        if (c_.run_time_limit_s > 0) pool.enforceTimeLimit(c_.run_time_limit_s, kTimeoutGrace_s);
        const auto end = pool.wait(std::chrono::milliseconds(200));
        if (end) ended(*end);
      }
    } catch (const std::exception&) {  // the pool kills the runs; the staging directory goes
      if (!o_.quiet) std::fputc('\n', stderr);  // ends the progress line
      throw;
    }
    progress(pool, true);
    return stop_signal_;
  }

  int jobs() const { return jobs_; }
  std::size_t doneNow() const { return done_now_; }
  double runWallSum() const { return run_wall_sum_; }
  double wall_s() const { return std::chrono::duration<double>(Clock::now() - t0_).count(); }

 private:
  void start(ProcessPool& pool, long k) {
    std::error_code ec;
    const fs::path rd = runDir(dir_, k);
    fs::remove_all(rd, ec);
    fs::create_directories(rd);
    writeFileAtomic(runScenarioPath(c_, dir_, k), runInputs(c_, k).yaml);
    pool.start(k, {o_.exe, "run", runScenarioPath(c_, dir_, k).string(), "--out", (rd / "sim").string(), "--no-render",
                   "--quiet"},
               rd / "log.txt");
  }

  void ended(const ChildEnd& end) {
    const fs::path rd = runDir(dir_, end.tag);
    const bool interrupted_run = stop_signal_ != 0 && (end.exit_code == 130 || end.exit_code == 143 ||
                                                       end.exit_code == 129 || end.signal != 0);
    if (interrupted_run) {  // not an outcome: --resume runs it again
      std::error_code ec;
      fs::remove_all(rd, ec);
      return;
    }
    const RunRecord r = recordRun(c_, rd, end, inputs_.at(end.tag));
    run_wall_sum_ += r.wall_s;
    failures_ += !r.passed;
    records_[r.index] = r;
    ++done_now_;
  }

  void progress(const ProcessPool& pool, bool final_line) {
    if (o_.quiet) return;
    const auto now = Clock::now();
    if (!final_line && !tty_ && now - last_print_ < std::chrono::seconds(5)) return;
    last_print_ = now;
    const std::size_t todo = pending_.size();
    const double el = std::chrono::duration<double>(now - t0_).count();
    const double eta = done_now_ > 0 ? el / static_cast<double>(done_now_) * static_cast<double>(todo - done_now_) : NAN;
    std::fprintf(stderr, "%ssweep: %zu/%zu done, %ld failed, %zu running, %s elapsed, ETA %s%s", tty_ ? "\r" : "",
                 records_.size(), sel_.runs.size(), failures_, pool.running(), formatDuration(el).c_str(),
                 done_now_ > 0 ? formatDuration(eta).c_str() : "?", tty_ && !final_line ? "   " : "\n");
    std::fflush(stderr);
  }

  const Campaign& c_;
  const SweepOptions& o_;
  const fs::path dir_;
  const Selection& sel_;
  const std::map<long, RunInputs>& inputs_;
  std::map<long, RunRecord>& records_;
  std::vector<long> pending_;
  std::size_t next_ = 0, done_now_ = 0;
  long failures_ = 0;
  int jobs_ = 1;
  int stop_signal_ = 0;
  double run_wall_sum_ = 0;
  const Clock::time_point t0_ = Clock::now();
  const bool tty_ = ::isatty(STDERR_FILENO) != 0;
  Clock::time_point last_print_ = Clock::now() - std::chrono::seconds(10);
};

// Stopped by a signal: consistent and resumable (the recorded runs, the campaign, state.json saying it is not
// complete); the message says how to go on.
SweepInterrupted interrupted(const Campaign& c, const SweepOptions& o, const fs::path& final_dir, const Selection& sel,
                             std::size_t recorded, int signal, outputs::StagedOutputDir& out) {
  writeFileAtomic(out.staging() / "state.json", stateJson(c, sel.name, false));
  out.commit();
  const std::string which = o.shards > 1 ? " --shard " + std::to_string(o.shard) + "/" + std::to_string(o.shards)
                            : o.only >= 0 ? " --only " + std::to_string(o.only)
                                          : "";
  return SweepInterrupted(signal, "interrupted: " + std::to_string(recorded) + " of " +
                                      std::to_string(sel.runs.size()) + " runs recorded in " + final_dir.string() +
                                      "; continue with: ccsim sweep " + o.campaign + " --out " + final_dir.string() +
                                      " --resume" + which);
}

}  // namespace

SweepReport sweep(const SweepOptions& o) {
  const Campaign c = loadCampaignOrThrow(o.campaign);
  const Selection sel = select(c, o);
  const std::map<long, RunInputs> inputs = checkRuns(c, sel.runs, o.quiet);
  if (o.check_only) {  // --check: nothing is written
    SweepReport report;
    report.runs = sel.runs.size();
    return report;
  }
  const fs::path final_dir = outDir(c, o);
  std::map<long, RunRecord> records;
  const std::unique_ptr<outputs::StagedOutputDir> out = openCampaignDir(c, o, final_dir, sel, records);
  const fs::path dir = out->staging();
  writeFileAtomic(dir / "campaign.yaml", c.composed);
  writeFileAtomic(dir / "base.yaml", c.base_effective_yaml);
  writeFileAtomic(dir / "state.json", stateJson(c, sel.name, false));

  outputs::installInterruptHandlers();
  SweepPass pass(c, o, dir, sel, inputs, records);
  const int stop_signal = pass.run();
  const double wall = pass.wall_s();
  if (stop_signal != 0) throw interrupted(c, o, final_dir, sel, records.size(), stop_signal, *out);
  std::vector<RunRecord> recs;
  for (auto& [k, r] : records) recs.push_back(r);
  Execution ex;
  ex.info.set("wall_s", Json::number(wall));
  ex.info.set("jobs", Json::number(pass.jobs()));
  ex.info.set("runs_this_session", Json::number(static_cast<double>(pass.doneNow())));
  ex.info.set("run_wall_s_sum", Json::number(pass.runWallSum()));
  ex.info.set("runs_per_core_hour",
              Json::number(wall > 0 ? static_cast<double>(pass.doneNow()) / (wall * pass.jobs() / 3600.0) : 0.0));
  ex.info.set("resumed", Json::boolean(o.resume));
  writeResults(c, dir, recs, sel.name, ex);
  writeFileAtomic(dir / "state.json", stateJson(c, sel.name, true));
  out->commit();
  SweepReport report;
  report.dir = final_dir;
  report.runs = recs.size();
  for (const auto& r : recs) report.passed += r.passed;
  report.wilson = wilson(report.passed, static_cast<long>(recs.size()));
  report.wall_s = wall;
  return report;
}

}  // namespace ccsim::campaign
