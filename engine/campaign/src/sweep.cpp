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

SweepReport sweep(const SweepOptions& o) {
  const Campaign c = loadCampaignOrThrow(o.campaign);
  std::vector<long> selected;
  std::string selection = "all";
  if (o.only >= 0) {
    if (o.only >= c.runs)
      throw CampaignError(CampaignError::Kind::Usage, "--only " + std::to_string(o.only) + ": the campaign has runs 0 to " +
                                                          std::to_string(c.runs - 1));
    selected.push_back(o.only);
    selection = "only " + std::to_string(o.only);
  } else {
    for (long k = o.shard; k < c.runs; k += o.shards) selected.push_back(k);
    if (o.shards > 1) selection = "shard " + std::to_string(o.shard) + "/" + std::to_string(o.shards);
  }
  // Every run's scenario, checked before anything starts. Only the drawn values are kept (a run's scenario text is
  // made again when it starts: the draws are deterministic), so memory stays bounded for a large campaign; a long
  // check says what it is doing.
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
      if (!o.quiet && Clock::now() - last > std::chrono::seconds(2)) {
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
  if (o.check_only) {  // --check: nothing is written
    SweepReport report;
    report.runs = selected.size();
    return report;
  }
  fs::path final_dir = o.out;
  if (final_dir.empty()) {
    std::string name = c.name;
    if (o.only >= 0) name += "-run-" + std::to_string(o.only);
    else if (o.shards > 1) name += "-shard-" + std::to_string(o.shard) + "-of-" + std::to_string(o.shards);
    final_dir = fs::path("out") / name;
  }
  std::error_code ec;
  const bool exists = fs::symlink_status(final_dir, ec).type() != fs::file_type::not_found;
  std::map<long, RunRecord> records;
  std::unique_ptr<sim::StagedOutputDir> out;
  try {
    sim::refuseInputAsOutput(final_dir, {fs::path(o.campaign), fs::path(c.base_path)}, "--out");
    if (o.resume) {
      if (!isCampaignDir(final_dir))
        throw sim::OutputDirError("--resume: " + final_dir.string() + " is not a campaign directory (campaign.yaml, state.json)");
      if (sim::readTextFile(final_dir / "campaign.yaml") != c.composed)
        throw sim::OutputDirError("--resume: " + final_dir.string() + " holds another campaign (its campaign.yaml differs from " +
                                  o.campaign + " as composed now)");
      // The base scenario (and all it extends) as it is now must be the one the recorded runs were drawn from.
      std::error_code bec;
      if (!fs::is_regular_file(final_dir / "base.yaml", bec) ||
          sim::readTextFile(final_dir / "base.yaml") != c.base_effective_yaml)
        throw sim::OutputDirError("--resume: the base scenario " + c.base_path +
                                  " (or a file it extends) changed since " + final_dir.string() +
                                  " ran (its base.yaml differs from the base as composed now)");
      const Json state = parseJson(sim::readTextFile(final_dir / "state.json"));
      if (state.find("selection") == nullptr || state.find("selection")->asString() != selection)
        throw sim::OutputDirError("--resume: " + final_dir.string() + " ran the selection '" +
                                  (state.find("selection") ? state.find("selection")->asString() : "?") + "', not '" + selection + "'");
      out = std::make_unique<sim::StagedOutputDir>(final_dir, true, sim::Replace::kAnyDirectory);
      for (const long k : selected) {
        if (auto r = readRunRecord(c, final_dir, k)) {
          sim::linkOrCopyFiles(runDir(final_dir, k), runDir(out->staging(), k));
          records[k] = *r;
        }
      }
    } else {
      if (exists && o.force && !isCampaignDir(final_dir))
        throw sim::OutputDirError("output path " + final_dir.string() +
                                  " is not a campaign directory: --force replaces only one a ccsim sweep wrote");
      out = std::make_unique<sim::StagedOutputDir>(final_dir, o.force, sim::Replace::kAnyDirectory);
    }
  } catch (const sim::OutputDirError&) {
    throw;
  } catch (const std::exception& e) {  // an unreadable campaign directory to resume, or one that cannot be made
    throw sim::OutputDirError(e.what());
  }
  const fs::path dir = out->staging();
  writeFileAtomic(dir / "campaign.yaml", c.composed);
  writeFileAtomic(dir / "base.yaml", c.base_effective_yaml);
  writeFileAtomic(dir / "state.json", stateJson(c, selection, false));

  sim::installInterruptHandlers();
  const auto t0 = Clock::now();
  std::vector<long> pending;
  for (const long k : selected)
    if (records.count(k) == 0) pending.push_back(k);
  const std::size_t todo = pending.size();
  std::size_t next = 0, done_now = 0;
  long failures = 0;
  for (const auto& [k, r] : records) failures += !r.passed;
  const bool tty = ::isatty(STDERR_FILENO) != 0;
  auto last_print = Clock::now() - std::chrono::seconds(10);
  const int jobs = std::max(1, std::min<int>(o.jobs, static_cast<int>(std::max<std::size_t>(todo, 1))));
  ProcessPool pool(jobs);
  auto progress = [&](bool final_line) {
    if (o.quiet) return;
    const auto now = Clock::now();
    if (!final_line && !tty && now - last_print < std::chrono::seconds(5)) return;
    last_print = now;
    const double el = std::chrono::duration<double>(now - t0).count();
    const double eta = done_now > 0 ? el / static_cast<double>(done_now) * static_cast<double>(todo - done_now) : NAN;
    std::fprintf(stderr, "%ssweep: %zu/%zu done, %ld failed, %zu running, %s elapsed, ETA %s%s", tty ? "\r" : "",
                 records.size(), selected.size(), failures, pool.running(), formatDuration(el).c_str(),
                 done_now > 0 ? formatDuration(eta).c_str() : "?", tty && !final_line ? "   " : "\n");
    std::fflush(stderr);
  };
  const std::string stem = fs::path(c.base_path).stem().string();
  int stop_signal = 0;
  double run_wall_sum = 0;
  try {
    for (;;) {
      if (const int sig = sim::interruptSignal(); sig != 0 && stop_signal == 0) {
        stop_signal = sig;
        pool.signalAll(SIGTERM);  // each run removes its own staging directory and exits
      }
      if (pool.running() == 0 && (stop_signal != 0 || next >= pending.size())) break;
      while (stop_signal == 0 && !pool.full() && next < pending.size()) {
        const long k = pending[next++];
        const fs::path rd = runDir(dir, k);
        fs::remove_all(rd, ec);
        fs::create_directories(rd);
        writeFileAtomic(runScenarioPath(c, dir, k), runInputs(c, k).yaml);
        pool.start(k, {o.exe, "run", runScenarioPath(c, dir, k).string(), "--out", (rd / "sim").string(), "--no-render",
                       "--quiet"},
                   rd / "log.txt");
      }
      progress(false);
      const auto end = pool.wait(std::chrono::milliseconds(200));
      if (!end) continue;
      const fs::path rd = runDir(dir, end->tag);
      const bool interrupted_run = stop_signal != 0 && (end->exit_code == 130 || end->exit_code == 143 ||
                                                        end->exit_code == 129 || end->signal != 0);
      if (interrupted_run) {  // not an outcome: --resume runs it again
        fs::remove_all(rd, ec);
        continue;
      }
      RunRecord r;
      r.index = end->tag;
      r.values = inputs[end->tag].values;
      r.seed = inputs[end->tag].seed;
      r.exit_code = end->exit_code;
      r.wall_s = end->wall_s;
      // The run's output; a run killed before it opened its log.txt has none (a log that is there but unreadable
      // is an error).
      const std::string log = fs::exists(fs::symlink_status(rd / "log.txt", ec)) ? sim::readTextFile(rd / "log.txt") : "";
      if (end->exit_code == 0) {
        r.status = "ok";
      } else {
        r.message = lastLine(log);
        r.status = end->signal != 0 ? "killed" : log.find("diverged") != std::string::npos ? "diverged" : "error";
      }
      for (const char* f : {"summary.json", "telemetry.csv"}) {
        if (fs::exists(rd / "sim" / f, ec)) fs::rename(rd / "sim" / f, rd / f, ec);
      }
      fs::remove_all(rd / "sim", ec);
      if (log.empty()) fs::remove(rd / "log.txt", ec);
      if (fs::is_regular_file(rd / "summary.json", ec)) r.summary = flatten(parseJson(sim::readTextFile(rd / "summary.json")));
      judge(c, r);
      writeRunRecord(rd, r);
      run_wall_sum += r.wall_s;
      failures += !r.passed;
      records[r.index] = r;
      ++done_now;
    }
  } catch (const std::exception&) {  // the pool kills the runs; the staging directory goes
    if (!o.quiet) std::fputc('\n', stderr);  // ends the progress line
    throw;
  }
  progress(true);
  const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
  if (stop_signal != 0) {
    // Consistent and resumable: the recorded runs, the campaign, state.json saying it is not complete.
    writeFileAtomic(dir / "state.json", stateJson(c, selection, false));
    out->commit();
    const std::string which = o.shards > 1 ? " --shard " + std::to_string(o.shard) + "/" + std::to_string(o.shards)
                              : o.only >= 0 ? " --only " + std::to_string(o.only)
                                            : "";
    throw SweepInterrupted(stop_signal, "interrupted: " + std::to_string(records.size()) + " of " +
                                            std::to_string(selected.size()) + " runs recorded in " +
                                            final_dir.string() + "; continue with: ccsim sweep " + o.campaign +
                                            " --out " + final_dir.string() + " --resume" + which);
  }
  std::vector<RunRecord> recs;
  for (auto& [k, r] : records) recs.push_back(r);
  Execution ex;
  ex.info.set("wall_s", Json::number(wall));
  ex.info.set("jobs", Json::number(jobs));
  ex.info.set("runs_this_session", Json::number(static_cast<double>(done_now)));
  ex.info.set("run_wall_s_sum", Json::number(run_wall_sum));
  ex.info.set("runs_per_core_hour",
              Json::number(wall > 0 ? static_cast<double>(done_now) / (wall * jobs / 3600.0) : 0.0));
  ex.info.set("resumed", Json::boolean(o.resume));
  writeResults(c, dir, recs, selection, ex);
  writeFileAtomic(dir / "state.json", stateJson(c, selection, true));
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
