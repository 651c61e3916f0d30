#include "ccsim/replay/replay.hpp"
#include "ccsim/version.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <optional>

#include "ccsim/log/run_log.hpp"
#include "ccsim/plant/spatial.hpp"
#include "ccsim/scenario/files.hpp"
#include "ccsim/scenario/load.hpp"
#include "ccsim/sim/frame_sink.hpp"
#include "ccsim/sim/summary_json.hpp"
#include "ccsim/outputs/output_dir.hpp"
#include "ccsim/scene/scene_builder.hpp"

namespace ccsim::replay {
using sim::FrameInfo;
using sim::FrameSink;
using sim::JsonObject;
namespace fs = std::filesystem;
namespace {

// A re-render writes at most this many frames: 9 h 15 min of film at 30 fps (ccsim render --help).
constexpr long kMaxFilmFrames = 1000000;

// A number for a message, in at most 6 significant digits ("1e+308", not 309 digits).
std::string seconds(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

constexpr double kTimeEps_s = 1e-9;

}  // namespace

// The state at time t from samples sorted by time: a sample at t itself when there is one (`exact`), else the
// linear interpolation of the two around it (the plant's interpolate, as the run makes its frames between
// plant steps). Planar or spatial states alike.
template <typename State>
static State stateAt(const std::vector<const State*>& samples, double t, bool& exact) {
  const auto it = std::lower_bound(samples.begin(), samples.end(), t - kTimeEps_s,
                                   [](const State* s, double v) { return s->t_s < v; });
  if (it == samples.end()) {
    exact = false;
    return *samples.back();
  }
  if (std::fabs((*it)->t_s - t) <= kTimeEps_s) {
    exact = true;
    return **it;
  }
  exact = false;
  if (it == samples.begin()) return **it;
  const State& a = **(it - 1);
  const State& b = **it;
  return plant::interpolate(a, b, (t - a.t_s) / (b.t_s - a.t_s));
}

LogTimeline::LogTimeline(const log::RunLog& run) : run_(run) {
  if (run.meta.spatial && !run.spatial_ticks.empty())
    for (const auto& st : run.spatial_ticks) spatial_samples_.push_back(&st);
  else if (run.meta.spatial)
    for (const auto& f : run.frames) spatial_samples_.push_back(&f.spatial_state);
  else if (!run.ticks.empty())
    for (const auto& st : run.ticks) samples_.push_back(&st);
  else
    for (const auto& f : run.frames) samples_.push_back(&f.state);
  const auto& cols = run.meta.telemetry_columns;
  const auto t_col = std::find(cols.begin(), cols.end(), "t_s");
  if (t_col == cols.end()) throw log::LogError("the log's telemetry has no t_s column");
  for (const auto& r : run.telemetry) row_t_.push_back(r[static_cast<std::size_t>(t_col - cols.begin())]);
}

LogTimeline::Frame LogTimeline::at(double t) const {
  Frame f;
  if (run_.meta.spatial)
    f.spatial_state = stateAt(spatial_samples_, t, f.exact);
  else
    f.state = stateAt(samples_, t, f.exact);
  // Rows the run had logged before a frame at t (a row at t itself comes after it: rows are logged before the
  // step, frames after); a logged frame at t says it exactly.
  const auto& frames = run_.frames;
  const auto fr = std::lower_bound(frames.begin(), frames.end(), t - kTimeEps_s,
                                   [](const log::LoggedFrame& a, double v) { return a.t_s() < v; });
  f.rows = static_cast<std::size_t>(std::lower_bound(row_t_.begin(), row_t_.end(), t - kTimeEps_s) - row_t_.begin());
  f.phase = frames.front().phase;
  if (fr != frames.end() && std::fabs(fr->t_s() - t) <= kTimeEps_s) {
    f.rows = static_cast<std::size_t>(fr->telemetry_rows);
    f.phase = fr->phase;
  } else if (fr != frames.begin()) {
    f.phase = (fr - 1)->phase;
  }
  return f;
}

std::string overrideKey(const scenario::Override& o) {
  const auto eq = o.assignment.find('=');
  return eq == std::string::npos ? o.assignment : o.assignment.substr(0, eq);
}

bool replayMayChange(const std::string& key) {
  if (key.rfind("render.", 0) == 0) return true;
  if (key.rfind("outputs.", 0) != 0) return false;
  for (const char* fixed : {"outputs.telemetry_every_ticks", "outputs.log", "outputs.log_ticks"})
    if (key == fixed || key.rfind(std::string(fixed) + ".", 0) == 0) return false;
  return true;
}

void checkLogMatchesScenario(const log::RunLog& run, const scenario::Scenario& s, const fs::path& log_path) {
  const bool spatial = s.system.dimension == "spatial";
  if (run.meta.spatial != spatial)
    throw log::LogError(log_path.string() + ": a " + (run.meta.spatial ? "spatial" : "planar") +
                        " log whose scenario is " + (spatial ? "spatial" : "planar") + ": a damaged or edited log");
  const std::size_t joints = spatial ? s.system.spatial.links.size() : s.system.arm.links.size();
  const std::size_t wheels = spatial ? s.system.spatial.wheels.size() : s.system.wheels.size();
  // The planar truss has two nodes a station, the spatial one plant::kPanelNodesPerStation.
  const std::size_t per_station = spatial ? static_cast<std::size_t>(plant::kPanelNodesPerStation) : 2;
  const std::size_t nodes = s.system.panel.enabled ? per_station * (static_cast<std::size_t>(s.system.panel.bays) + 1) : 0;
  auto mismatch = [&](const char* what, std::size_t logged, std::size_t expected) {
    if (logged != expected)
      throw log::LogError(log_path.string() + ": its " + what + " attribute is " + std::to_string(logged) +
                          " where its scenario has " + std::to_string(expected) + ": a damaged or edited log");
  };
  if (spatial) {
    mismatch("target", run.meta.has_target ? 1 : 0, s.system.spatial.target.enabled ? 1 : 0);
    mismatch("slosh", run.meta.has_slosh ? 1 : 0, s.system.slosh.enabled ? 1 : 0);
  }
  mismatch("joints", run.meta.joints, joints);
  mismatch("wheels", run.meta.wheels, wheels);
  mismatch("panel_nodes", run.meta.panel_nodes, nodes);
}

namespace {

void checkOptions(const ReplayOptions& opt) {
  std::vector<std::string> refused;
  for (const auto& o : opt.overrides)
    if (!replayMayChange(overrideKey(o))) refused.push_back(overrideKey(o));
  if (!refused.empty()) {
    std::string list;
    for (const auto& k : refused) list += (list.empty() ? "" : ", ") + k;
    throw ReplayError("--set " + list + ": a re-render may change render.* and outputs.* only (not "
                      "outputs.telemetry_every_ticks or outputs.log*); other keys change the run itself: run it again "
                      "with `ccsim run`");
  }
  if (!(opt.speed > 0) || opt.speed > 1000) throw ReplayError("--speed must be in (0, 1000]");
  if (!(opt.from_s >= 0)) throw ReplayError("--from must be a time >= 0");
}

// The run's log, with at least one frame and every frame's time a finite number.
log::RunLog readRunLog(const fs::path& log_path) {
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(log_path, ec)))
    throw log::LogError(log_path.string() + ": no such file (RUN_DIR must be the directory of a run with "
                        "outputs.log: true)");
  log::RunLog run = log::readLogProcess(log_path);  // libhdf5 crashing stays in the reader
  if (run.frames.empty()) throw log::LogError(log_path.string() + ": the log has no frames (a run shorter than a frame)");
  for (const auto& f : run.frames)
    if (!std::isfinite(f.t_s()))
      throw log::LogError(log_path.string() + ": a frame's time is not a finite number (a damaged or foreign log)");
  return run;
}

// The film: which stretch of the run, at what clock, in how many frames.
struct FilmPlan {
  double t0 = 0, t1 = 0, last_t = 0;  // run seconds: the stretch filmed, the run's last frame
  bool as_run = false;                // the run's frames, one for one
  long run_frame0 = -1;               // a window of the run's frames on its clock: the run's index of its first; -1: none
  double step_s = 0;                  // run seconds a film frame
  long frames = 0;
  int decimals = 2;                   // the caption's time digits
};

FilmPlan planFilm(const log::RunLog& run, const scenario::Scenario& s, const ReplayOptions& opt) {
  FilmPlan p;
  p.last_t = run.frames.back().t_s();
  p.t0 = opt.from_s;
  p.t1 = std::min(opt.to_s, p.last_t);
  if (p.t0 > p.t1 + kTimeEps_s)
    throw ReplayError("--from " + seconds(p.t0) + " s is past " +
                      (opt.to_s < p.last_t ? "--to" : "the run's last frame, " + seconds(p.last_t) + " s"));
  const double fps = s.render.fps;
  const bool whole = p.t0 <= kTimeEps_s && p.t1 >= p.last_t - kTimeEps_s;
  const bool same_clock = opt.speed == 1 && std::fabs(fps - run.meta.fps) < 1e-12;
  p.as_run = whole && same_clock;
  // Frame times in run seconds: the film runs at fps, `speed` run seconds a film second.
  p.step_s = opt.speed / fps;
  // The film's frame count, checked before anything is drawn: a tiny --speed (or a huge render.fps) asks for more
  // frames than any film needs, and past 2^63 the count would wrap.
  const double frames_wanted = p.as_run ? static_cast<double>(run.frames.size())
                                        : std::floor((p.t1 - p.t0) / p.step_s + kTimeEps_s) + 1;
  if (!(frames_wanted >= 1) || frames_wanted > kMaxFilmFrames)
    throw ReplayError("the film would have " + seconds(frames_wanted) + " frames (" + seconds(p.t1 - p.t0) +
                      " s of the run at --speed " + seconds(opt.speed) + ", " + seconds(fps) +
                      " fps): at most " + std::to_string(kMaxFilmFrames) + "; raise --speed or narrow --from/--to");
  p.frames = static_cast<long>(frames_wanted);
  // On the run's clock, starting on one of its frames, the film's frame j is the run's frame run_frame0 + j: its
  // snapshots are selected and named as the run's (a window's files match the whole run's).
  const double first = p.t0 * fps;
  if (!p.as_run && same_clock && std::fabs(first - std::round(first)) < 1e-6) p.run_frame0 = std::lround(first);
  p.decimals = std::max(2, static_cast<int>(std::ceil(std::log10(1.0 / p.step_s) - 1e-9)));
  return p;
}

// A film other than the run's own: Fig. 8 is of the whole run at its own clock (not written); snapshot times are run
// times, mapped onto the film's frames unless the film's frames are the run's (a window on its clock).
void retimeOutputs(scenario::Scenario& s, const FilmPlan& p, const ReplayOptions& opt) {
  if (p.as_run) return;
  if (s.outputs.fig8.enabled && !opt.quiet)
    std::fprintf(stderr, "ccsim: render: fig8.png is of the whole run at its own frame rate: not written with "
                         "--from, --to, --speed or another render.fps\n");
  s.outputs.fig8.enabled = false;
  if (p.run_frame0 >= 0) return;  // the run's frame indices: its snapshot times as they are
  std::vector<double> mapped;
  for (double t : s.outputs.snapshot_times_s)
    if (t >= p.t0 - kTimeEps_s && t <= p.t1 + kTimeEps_s) mapped.push_back((t - p.t0) / opt.speed);
  s.outputs.snapshot_times_s = mapped;
}

// --out, or beside the run, named after it as resolved: `render .` inside RUN writes RUN-render beside RUN (not
// RUN/.-render), `render ..` the parent's name with -render beside it.
fs::path replayOutDir(const ReplayOptions& opt) {
  if (!opt.out_dir.empty()) return opt.out_dir;
  std::error_code rec;
  fs::path base = fs::weakly_canonical(fs::absolute(opt.run_dir), rec);
  if (rec) base = fs::absolute(opt.run_dir).lexically_normal();
  if (base.filename().empty()) base = base.parent_path();
  return base.parent_path() / (base.filename().string() + "-render");
}

// Every film frame to the sink, with the telemetry rows each had seen, then the rest of the telemetry (the figures
// are of the whole run). Returns whether every frame was a logged one (none interpolated).
bool drawFilm(const log::RunLog& run, const LogTimeline& timeline, const FilmPlan& p, FrameSink& frames) {
  std::size_t fed = 0;  // telemetry rows handed to the frames so far
  auto feed = [&](std::size_t rows) {
    for (; fed < rows && fed < run.telemetry.size(); ++fed) frames.record(run.telemetry[fed]);
  };
  const bool spatial = run.meta.spatial;
  // A logged or interpolated state to the sink, as its dimension is drawn.
  auto draw = [&](long k, const plant::PlantState& st, const plant::SpatialPlantState& sst, const FrameInfo& info) {
    if (spatial)
      frames.spatialFrame(k, sst, info);
    else
      frames.frame(k, st, info);
  };
  bool all_exact = true;
  if (p.as_run) {
    for (const auto& f : run.frames) {
      outputs::throwIfInterrupted(f.t_s());
      feed(static_cast<std::size_t>(f.telemetry_rows));
      draw(f.index, f.state, f.spatial_state, FrameInfo{run.meta.controller, f.phase, 2});
    }
  } else {
    for (const auto& f : run.frames) {  // the path so far
      if (f.t_s() >= p.t0 - kTimeEps_s) break;
      if (spatial)
        frames.spatialPass(f.spatial_state);
      else
        frames.pass(f.state);
    }
    for (long j = 0; j < p.frames; ++j) {
      const double t = p.t0 + static_cast<double>(j) * p.step_s;
      outputs::throwIfInterrupted(t);
      const LogTimeline::Frame f = timeline.at(t);
      all_exact = all_exact && f.exact;
      feed(f.rows);
      draw(j, f.state, f.spatial_state,
           FrameInfo{run.meta.controller, f.phase, p.decimals, p.run_frame0 >= 0 ? p.run_frame0 + j : -1});
    }
  }
  feed(run.telemetry.size());
  return all_exact;
}

std::string replaySummary(const log::RunLog& run, const scenario::Scenario& s, const fs::path& log_path,
                          const FilmPlan& p, const ReplayOptions& opt, bool all_exact, double wall_s) {
  JsonObject summary;
  summary.set("scenario.name", s.name);
  summary.set("provenance.ccsim_version", std::string(kVersion));  // the version that rendered; the log's is below
  summary.set("provenance.run_ccsim_version", run.meta.ccsim_version);
  summary.set("controller.law", run.meta.controller);
  summary.set("render.source_log", log_path.string());
  summary.set("render.source_scenario_sha256", run.meta.scenario_sha256);
  summary.set("render.from_s", p.as_run ? 0.0 : p.t0);
  summary.set("render.to_s", p.as_run ? p.last_t : p.t0 + static_cast<double>(p.frames - 1) * p.step_s);
  summary.set("render.speed", opt.speed);
  summary.set("render.frames", p.frames);
  summary.set("render.interpolated", !p.as_run && !all_exact);
  summary.set("render.video", s.outputs.video);
  summary.set("timing.wall_s", wall_s);
  return summary.dump();
}

}  // namespace

ReplayResult replayRun(const ReplayOptions& opt) {
  const auto wall_start = std::chrono::steady_clock::now();
  checkOptions(opt);
  const fs::path log_path = opt.run_dir / "log.h5";
  const log::RunLog run = readRunLog(log_path);
  scenario::LoadedScenario loaded = scenario::loadScenarioText(run.meta.scenario_text, log_path.string() + ":/scenario",
                                                               run.meta.source_path, opt.overrides, {.rendering = true});
  scenario::Scenario& s = loaded.scenario;
  checkLogMatchesScenario(run, s, log_path);
  if (!s.render.enabled) throw ReplayError("render.enabled is false: nothing to film");
  if (run.meta.spatial) s = sim::spatialFilmScenario(s, opt.quiet);
  const FilmPlan plan = planFilm(run, s, opt);
  retimeOutputs(s, plan, opt);
  const LogTimeline timeline(run);

  const fs::path out_dir = replayOutDir(opt);
  outputs::checkOutputPath(out_dir, opt.force, outputs::Replace::kCcsimOutput);
  outputs::refuseInputAsOutput(out_dir, {opt.run_dir}, "--out");
  std::optional<outputs::StagedOutputDir> staged;  // outlives the sink (its render thread may be writing into it)
  FrameSink frames(s, run.meta.telemetry_columns, scenario::dataDir(), true);
  outputs::StagedOutputDir& out = staged.emplace(out_dir, opt.force, outputs::Replace::kCcsimOutput);
  frames.open(out.staging());
  outputs::writeTextFile(out.staging() / "scenario.yaml",
                "# Effective scenario of a re-render (`ccsim render`) of " + log_path.string() +
                    " (run scenario sha256 " + run.meta.scenario_sha256 + ").\n" + scenario::emitYaml(loaded.effective));
  const bool all_exact = drawFilm(run, timeline, plan, frames);
  frames.finish();

  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  outputs::writeTextFile(out.staging() / "summary.json", replaySummary(run, s, log_path, plan, opt, all_exact, wall_s));
  outputs::throwIfInterrupted(plan.t1);
  out.commit();
  return ReplayResult{out.final(), plan.frames, wall_s, plan.as_run || all_exact};
}

}  // namespace ccsim::replay
