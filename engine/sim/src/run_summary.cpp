#include "run_summary.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "ccsim/control/supervisor.hpp"
#include "run_files.hpp"
#include "telemetry_row.hpp"

namespace ccsim::sim {
namespace {

void addMotion(JsonObject& summary, const RunRecord& r) {
  const scenario::Scenario& s = r.scenario;
  const Metrics& m = r.metrics;
  summary.set("momentum.max_rel_drift", m.relDrift());
  summary.set("momentum.max_linear_drift_Ns", m.max_dp);
  summary.set("momentum.max_angular_drift_Nms", m.max_dl);
  summary.set("attitude.max_error_deg", m.max_attitude_error_deg);
  if (r.task_law) {
    summary.set("ee.max_free_error_m", r.max_free_ee_error_m);
    return;
  }
  double final_joint_error_deg = 0;
  for (std::size_t j = 0; j < s.system.arm.links.size(); ++j)
    final_joint_error_deg = std::max(final_joint_error_deg,
                                     std::fabs(std::remainder(r.final_state.joint_angle_rad[j] -
                                                                  s.trajectory.joint_goal_rad[j], 2 * M_PI)) *
                                         kRadToDeg);
  summary.set("joints.max_tracking_error_deg", m.max_joint_error_deg);
  summary.set("joints.final_error_deg", final_joint_error_deg);
}

void addContact(JsonObject& summary, const RunRecord& r) {
  const ContactMetrics& c = r.contact;
  const double window_s = r.scenario.trajectory.capture_window_s;
  const bool touched = c.first_time_s >= 0;
  summary.set("contact.first_time_s", touched ? c.first_time_s : std::nan(""));
  summary.set("contact.last_time_s", touched ? c.last_time_s : std::nan(""));
  summary.set("contact.peak_force_N", c.peak_N);
  summary.set("contact.final_force_N", c.final_count > 0 ? c.final_sum / static_cast<double>(c.final_count) : 0.0);
  summary.set("contact.losses", c.losses);
  summary.set("contact.duration_s", c.duration_s);
  summary.set("contact.longest_hold_s", c.longest_streak_s);
  summary.set("contact.capture_window_s", window_s);
  summary.set("contact.held_capture_window", touched && c.longest_streak_s >= window_s);
}

void addCapture(JsonObject& summary, const RunRecord& r) {
  const CaptureMetrics& c = r.capture;
  const bool touched = r.contact.first_time_s >= 0;
  const bool grasped = c.grasp_time_s >= 0;
  summary.set("capture.grasped", grasped);
  summary.set("capture.grasp_time_s", grasped ? c.grasp_time_s : std::nan(""));
  summary.set("capture.contact_before_grasp_s", grasped && touched ? c.grasp_time_s - r.contact.first_time_s : std::nan(""));
  summary.set("capture.peak_grasp_force_N", c.peak_grasp_force_N);
  // From the grasp; null if the quantity never settled, or its hold did not fit before the end.
  auto fromGrasp = [&](const SettlingDetector& d) {
    return grasped && d.settled() ? d.settledTime() - c.grasp_time_s : std::nan("");
  };
  summary.set("capture.settled_time_s", fromGrasp(c.settled));
  summary.set("capture.detumbled_time_s", fromGrasp(c.detumbled));
  // With system.arm.brakes: from the grasp to the brakes' engagement (the plant's switch); null if they never engaged.
  if (r.scenario.system.arm.brakes.enabled)
    summary.set("capture.rigidised_time_s", grasped && r.final_state.brake_engaged_time_s >= 0
                                                ? r.final_state.brake_engaged_time_s - c.grasp_time_s
                                                : std::nan(""));
  // Over the run's last window, all of it after the grasp; null if the grasp fell inside it or never happened.
  const bool window = grasped && c.grasp_time_s <= c.window_start_s && c.relative_speed_mps.count > 0;
  summary.set("capture.relative_speed_rms_mps", window ? c.relative_speed_mps.rms() : std::nan(""));
  summary.set("capture.relative_speed_max_mps", window ? c.relative_speed_mps.max : std::nan(""));
  summary.set("capture.relative_rate_rms_dps", window ? c.relative_rate_radps.rms() * kRadToDeg : std::nan(""));
  summary.set("capture.relative_rate_max_dps", window ? c.relative_rate_radps.max * kRadToDeg : std::nan(""));
  summary.set("capture.final_relative_speed_mps", relativeSpeed(r.final_state));
  summary.set("capture.final_relative_rate_dps", std::fabs(relativeRate(r.final_state)) * kRadToDeg);
}

}  // namespace

JsonObject summarise(const RunRecord& run) {
  JsonObject summary;
  addRunIdentity(summary,
                 {run.scenario, run.law, run.effective_yaml, run.steps, run.wall_s, run.rendering, run.frames});
  addMotion(summary, run);
  addContact(summary, run);
  if (run.scenario.system.gripper.enabled) addCapture(summary, run);
  return summary;
}

// capture.outcome, .reason, .attempts, .faults and the supervisor's transitions (docs/outputs.md): the controller's
// own decisions; a capture still pending when the run ends is `missed`, with what it was doing as the reason.
void writeOutcome(JsonObject& summary, const control::Controller& controller) {
  const control::ControlTargets& tg = controller.targets();
  if (*tg.outcome == '\0') return;
  const control::CaptureSupervisor* sup = controller.supervisor();
  const bool pending = std::string(tg.outcome) == "pending";
  summary.set("capture.outcome", pending ? std::string("missed") : std::string(tg.outcome));
  summary.set("capture.reason", std::string(pending ? (sup ? sup->finalReason() : "the run ended before the grasp")
                                                    : tg.outcome_reason));
  summary.set("capture.attempts", static_cast<long>(tg.attempts));
  summary.set("capture.faults", static_cast<long>(tg.faults));
  if (sup == nullptr) return;
  std::string events;
  for (std::size_t i = 0; i < std::min(sup->transitionCount(), control::CaptureSupervisor::kMaxTransitions); ++i) {
    const control::Transition& e = sup->transition(i);
    char t[32];
    std::snprintf(t, sizeof t, "%.3f", e.t_s);
    if (!events.empty()) events += "; ";
    events += std::string(t) + " s " + control::phaseName(e.to) + " (" + e.reason + ")";
  }
  summary.set("capture.transitions", events);
  summary.set("capture.transition_count", static_cast<long>(sup->transitionCount()));
  summary.set("capture.approach_duration_s", tg.approach_duration_s);
  summary.set("capture.approach_wheel_torque_Nm", tg.approach_wheel_torque_Nm);
}

}  // namespace ccsim::sim
