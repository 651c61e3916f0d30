#pragma once
// summary.json of a finished run (docs/outputs.md): the metrics the run observed, under their stable names.
#include <string>

#include "ccsim/control/controller.hpp"
#include "ccsim/plant/plant.hpp"
#include "ccsim/scenario/scenario.hpp"
#include "ccsim/sim/summary_json.hpp"
#include "run_metrics.hpp"

namespace ccsim::sim {

// What a finished run hands the summary (all of it the run's, borrowed for the call).
struct RunRecord {
  const scenario::Scenario& scenario;
  const std::string& law;             // the law that ran
  const std::string& effective_yaml;  // the effective scenario without scenario.yaml's two comment lines
  const plant::PlantState& final_state;
  long steps = 0;                     // plant steps simulated
  double wall_s = 0;                  // wall-clock time of the run
  bool task_law = false;              // the law tracks the EE (not joint_pd)
  const Metrics& metrics;
  const ContactMetrics& contact;
  const CaptureMetrics& capture;      // read only with a gripper
  double max_free_ee_error_m = 0;     // task laws: before the first contact
  bool rendering = false;
  long frames = 0;                    // frames rendered
};

JsonObject summarise(const RunRecord& run);

// capture.outcome, .reason, .attempts, .faults and the supervisor's transitions (docs/outputs.md): the controller's
// own decisions; a capture still pending when the run ends is `missed`, with what it was doing as the reason.
void writeOutcome(JsonObject& summary, const control::Controller& controller);

}  // namespace ccsim::sim
