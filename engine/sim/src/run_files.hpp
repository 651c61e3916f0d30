#pragma once
// What every run, planar or spatial, writes and checks the same way: its scenario.yaml's text, the inputs --out must
// never name, log.h5's meta, and the keys of summary.json that say which run it was (docs/outputs.md).
#include <filesystem>
#include <string>
#include <vector>

#include "ccsim/log/run_log.hpp"
#include "ccsim/scenario/scenario.hpp"
#include "ccsim/sim/runner.hpp"
#include "ccsim/sim/summary_json.hpp"

namespace ccsim::sim {

// scenario.yaml: two comment lines (what it is, where it came from), then the effective scenario.
std::string runScenarioText(const scenario::Scenario& s, const std::string& effective_yaml);

// What --out names, checked before anything is simulated, and never one of the run's inputs: its scenario file and,
// for a spatial chaser from a URDF, that file. Throws outputs::OutputDirError.
void checkRunOutput(const scenario::Scenario& s, const RunOptions& options);

// log.h5's meta of a run (docs/outputs.md "log.h5") but its state's dimensions, which the caller sets: the version,
// the scenario.yaml text and its hash, the law, the frame rate, the telemetry's columns, whether ticks are logged.
log::LogMeta runLogMeta(const scenario::Scenario& s, const std::string& scenario_text, const std::string& law,
                        const std::vector<std::string>& columns);

// scenario.name, provenance.*, controller.law, timing.* and render.* (summary.json).
struct RunIdentity {
  const scenario::Scenario& scenario;
  const std::string& law;             // the law that ran
  const std::string& effective_yaml;  // the effective scenario without scenario.yaml's two comment lines
  long steps = 0;                     // plant steps simulated
  double wall_s = 0;                  // wall-clock time of the run
  bool rendering = false;
  long frames = 0;                    // frames rendered
};
void addRunIdentity(JsonObject& summary, const RunIdentity& run);

}  // namespace ccsim::sim
