#pragma once
// `ccsim run` of a spatial system (system.dimension: spatial): the spatial plant (docs/plant.md, "The spatial plant")
// with its sensors, estimator and task law (or its actuators off: controller.law: none), its state and the law's
// in telemetry.csv, its metrics in summary.json (docs/outputs.md, "Spatial runs"), its states in log.h5 and its film
// (docs/render.md, "Spatial films").
#include "ccsim/scenario/scenario.hpp"
#include "ccsim/sim/runner.hpp"

namespace ccsim::sim {

// Throws std::runtime_error for what a spatial run cannot do yet (the brakes, a planar-only law), before any output
// exists; otherwise as runScenario.
RunResult runSpatialScenario(const scenario::LoadedScenario& loaded, const RunOptions& options);

}  // namespace ccsim::sim
