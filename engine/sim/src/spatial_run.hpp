#pragma once
// `ccsim run` of a spatial system (system.dimension: spatial): the spatial plant (docs/plant.md, "The spatial plant")
// with its actuators off (controller.law: none; the 3-D sensors and laws are not built yet), its state in
// telemetry.csv and its momentum's drift in summary.json (docs/outputs.md, "Spatial runs"). Not yet filmed or logged.
#include "ccsim/scenario/scenario.hpp"
#include "ccsim/sim/runner.hpp"

namespace ccsim::sim {

// Throws std::runtime_error for what a spatial run cannot do yet (a law, frames, log.h5), before any output exists;
// otherwise as runScenario.
RunResult runSpatialScenario(const scenario::LoadedScenario& loaded, const RunOptions& options);

}  // namespace ccsim::sim
