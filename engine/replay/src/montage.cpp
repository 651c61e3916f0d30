#include "ccsim/replay/montage.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <optional>

#include "ccsim/log/run_log.hpp"
#include "ccsim/scenario/files.hpp"
#include "ccsim/scenario/load.hpp"
#include "ccsim/sim/frame_sink.hpp"
#include "ccsim/sim/summary_json.hpp"
#include "ccsim/outputs/output_dir.hpp"
#include "ccsim/replay/replay.hpp"

namespace ccsim::replay {
using sim::JsonObject;
using sim::MontageJob;
using sim::MontageTile;
using sim::drawMontage;
namespace fs = std::filesystem;
namespace {

constexpr double kTimeEps_s = 1e-9;
constexpr std::size_t kMaxRuns = 6;

// "CxR": columns x rows.
void parseLayout(const std::string& text, std::size_t runs, int& cols, int& rows) {
  if (text == "overlay") {
    cols = rows = 1;
    return;
  }
  if (text.empty()) {
    cols = runs <= 3 ? static_cast<int>(runs) : (runs == 4 ? 2 : 3);
    rows = runs <= 3 ? 1 : 2;
    return;
  }
  char x = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%dx%d%c", &cols, &rows, &extra) != 2 || cols < 1 || rows < 1 || cols > 6 || rows > 6)
    throw ReplayError("--layout " + text + ": expected COLUMNSxROWS (e.g. 1x2, 2x1, 2x2) or overlay");
  (void)x;
  if (static_cast<std::size_t>(cols * rows) < runs)
    throw ReplayError("--layout " + text + " has " + std::to_string(cols * rows) + " tiles for " +
                      std::to_string(runs) + " runs");
}

}  // namespace

MontageResult montageRuns(const MontageOptions& opt) {
  const auto wall_start = std::chrono::steady_clock::now();
  if (opt.runs.size() < 2 || opt.runs.size() > kMaxRuns)
    throw ReplayError("a montage films 2 to " + std::to_string(kMaxRuns) + " runs, not " + std::to_string(opt.runs.size()));
  if (!opt.labels.empty() && opt.labels.size() != opt.runs.size())
    throw ReplayError("--labels names " + std::to_string(opt.labels.size()) + " runs of " + std::to_string(opt.runs.size()));
  for (const auto& o : opt.overrides)
    if (!replayMayChange(overrideKey(o)))
      throw ReplayError("--set " + overrideKey(o) + ": a montage may change render.* and outputs.* only");
  int cols = 1, rows = 1;
  parseLayout(opt.layout, opt.runs.size(), cols, rows);

  std::vector<log::RunLog> logs;
  std::vector<scenario::LoadedScenario> scenarios;
  for (const auto& dir : opt.runs) {
    const fs::path p = dir / "log.h5";
    std::error_code ec;
    if (!fs::exists(fs::symlink_status(p, ec)))
      throw log::LogError(p.string() + ": no such file (each RUN must be the directory of a run with outputs.log: true)");
    logs.push_back(log::readLogProcess(p));  // libhdf5 crashing stays in the reader
    if (logs.back().frames.empty()) throw log::LogError(p.string() + ": the log has no frames");
    scenarios.push_back(scenario::loadScenarioText(logs.back().meta.scenario_text, p.string() + ":/scenario",
                                                   logs.back().meta.source_path, opt.overrides, {.rendering = true}));
    checkLogMatchesScenario(logs.back(), scenarios.back().scenario, p);
    if (logs.back().meta.spatial != logs.front().meta.spatial)
      throw ReplayError(p.string() + ": a " + (logs.back().meta.spatial ? "spatial" : "planar") + " run in a montage of " +
                        (logs.front().meta.spatial ? "spatial" : "planar") +
                        " runs: a montage's runs are all planar or all spatial");
    // A spatial run's tile and the film draw what a spatial film draws (no live panels, no plots/).
    if (logs.back().meta.spatial)
      scenarios.back().scenario = sim::spatialFilmScenario(scenarios.back().scenario, opt.quiet || logs.size() > 1);
  }
  MontageJob job;
  job.film = scenarios.front().scenario;
  job.cols = cols;
  job.rows = rows;
  job.overlay = opt.layout == "overlay";
  job.data_dir = scenario::dataDir();
  const double fps = job.film.render.fps;
  if (job.film.render.width / cols < 64 || job.film.render.height / rows < 64)
    throw ReplayError("render.width x render.height " + std::to_string(job.film.render.width) + "x" +
                      std::to_string(job.film.render.height) + " is too small for " + std::to_string(cols) + "x" +
                      std::to_string(rows) + " tiles (64 px at least each)");
  // One clock: the film's fps over the longest run; a shorter run holds its last state, marked ended.
  double t_end = 0;
  for (const auto& l : logs) t_end = std::max(t_end, l.frames.back().t_s());
  const long n = static_cast<long>(std::floor(t_end * fps + kTimeEps_s)) + 1;
  for (std::size_t i = 0; i < logs.size(); ++i) {
    MontageTile tile;
    tile.scenario = scenarios[i].scenario;
    tile.label = opt.labels.empty() ? fs::path(opt.runs[i]).lexically_normal().filename().string() : opt.labels[i];
    if (tile.label.empty()) tile.label = fs::path(opt.runs[i]).lexically_normal().parent_path().filename().string();
    tile.controller = logs[i].meta.controller;
    tile.columns = logs[i].meta.telemetry_columns;
    tile.telemetry = logs[i].telemetry;
    const LogTimeline timeline(logs[i]);
    const double last = logs[i].frames.back().t_s();
    tile.spatial = logs[i].meta.spatial;
    for (long j = 0; j < n; ++j) {
      const double t = static_cast<double>(j) / fps;
      const bool ended = t > last + kTimeEps_s;
      LogTimeline::Frame f = timeline.at(std::min(t, last));
      if (tile.spatial)
        tile.spatial_states.push_back(std::move(f.spatial_state));
      else
        tile.states.push_back(std::move(f.state));
      tile.rows.push_back(ended ? logs[i].telemetry.size() : f.rows);
      tile.phases.push_back(f.phase);
      tile.ended.push_back(ended);
    }
    job.tiles.push_back(std::move(tile));
  }

  const fs::path out_dir = opt.out_dir.empty() ? fs::path("out") / "montage" : opt.out_dir;
  outputs::checkOutputPath(out_dir, opt.force, outputs::Replace::kCcsimOutput);
  outputs::refuseInputAsOutput(out_dir, opt.runs, "--out");
  outputs::throwIfInterrupted(0);
  outputs::StagedOutputDir out(out_dir, opt.force, outputs::Replace::kCcsimOutput);
  job.dir = out.staging();
  std::string runs;
  for (const auto& r : opt.runs) runs += "#   " + r.string() + "\n";
  outputs::writeTextFile(out.staging() / "scenario.yaml", "# Effective scenario of a montage (`ccsim montage`): the film's render.* and "
                                             "outputs.* are these, the first run's with --set, of the runs\n" +
                                                 runs + scenario::emitYaml(scenarios.front().effective));
  drawMontage(job);
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  JsonObject summary;
  std::string names;
  for (const auto& t : job.tiles) names += (names.empty() ? "" : ", ") + t.label;
  summary.set("montage.runs", names);
  summary.set("montage.layout", job.overlay ? std::string("overlay") : std::to_string(cols) + "x" + std::to_string(rows));
  summary.set("render.frames", n);
  summary.set("render.video", job.film.outputs.video);
  summary.set("timing.wall_s", wall_s);
  outputs::writeTextFile(out.staging() / "summary.json", summary.dump());
  outputs::throwIfInterrupted(t_end);
  out.commit();
  return MontageResult{out.final(), n, wall_s};
}

}  // namespace ccsim::replay
