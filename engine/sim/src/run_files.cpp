#include "run_files.hpp"

#include "ccsim/log/run_log.hpp"
#include "ccsim/outputs/output_dir.hpp"
#include "ccsim/version.hpp"

namespace ccsim::sim {

std::string runScenarioText(const scenario::Scenario& s, const std::string& effective_yaml) {
  return "# Effective scenario of this run (extends, --set overrides and defaults applied).\n"
         "# Source: " + s.source_path + "\n" + effective_yaml;
}

void checkRunOutput(const scenario::Scenario& s, const RunOptions& opt) {
  outputs::checkOutputPath(opt.out_dir, opt.force, outputs::Replace::kCcsimOutput);  // docs/outputs.md
  std::vector<std::filesystem::path> inputs;
  if (!s.source_path.empty()) inputs.push_back(s.source_path);  // a run's own scenario.yaml among them
  if (!s.system.spatial.urdf_file.empty()) inputs.push_back(s.system.spatial.urdf_file);
  if (!inputs.empty()) outputs::refuseInputAsOutput(opt.out_dir, inputs, "--out");
}

log::LogMeta runLogMeta(const scenario::Scenario& s, const std::string& scenario_text, const std::string& law,
                        const std::vector<std::string>& columns) {
  log::LogMeta meta;
  meta.ccsim_version = kVersion;
  meta.scenario_text = scenario_text;
  meta.scenario_sha256 = log::sha256Hex(scenario_text);
  meta.source_path = s.source_path;
  meta.controller = law;
  meta.fps = s.render.fps;
  meta.telemetry_columns = columns;
  meta.ticks = s.outputs.log_ticks;
  return meta;
}

void addRunIdentity(JsonObject& summary, const RunIdentity& r) {
  const double dt = r.scenario.simulation.step_s;
  summary.set("scenario.name", r.scenario.name);
  summary.set("provenance.ccsim_version", std::string(kVersion));
  // Of the effective scenario without its two comment lines (the source's path): equal for equal scenarios wherever
  // they came from; `tail -n +3 scenario.yaml | sha256sum` gives it.
  summary.set("provenance.effective_scenario_sha256", log::sha256Hex(r.effective_yaml));
  summary.set("controller.law", r.law);
  summary.set("timing.sim_duration_s", static_cast<double>(r.steps) * dt);
  summary.set("timing.steps", r.steps);
  summary.set("timing.wall_s", r.wall_s);
  summary.set("timing.real_time_factor", r.wall_s > 0 ? static_cast<double>(r.steps) * dt / r.wall_s : 0.0);
  summary.set("render.frames", r.rendering ? r.frames : 0L);
  summary.set("render.video", r.rendering && r.scenario.outputs.video);
}

}  // namespace ccsim::sim
