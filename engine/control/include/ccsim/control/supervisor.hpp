#pragma once
// The capture's supervisor (docs/control.md, "Supervisor"): one small state machine above the laws it switches. It
// decides the phase from what the controller measured this tick, turns every fault into a defined response (back off
// to the stand-off and retry, up to a set count; else abort, the base attitude held and the arm clear of the target)
// and ends in a named outcome. Every transition is recorded with its time and reason. No allocation per tick: the
// record is a fixed array, the reasons are string literals.
#include <array>
#include <cstddef>

#include "ccsim/ports/capture_phase.hpp"

namespace ccsim::control {

// The phases are telemetry's `phase` codes (ports/capture_phase.hpp).
using ports::CapturePhase;
using ports::phaseName;

enum class CaptureOutcome { Pending, Captured, Missed, Aborted };
const char* outcomeName(CaptureOutcome o);

// What the controller measured this tick, for the supervisor's decisions.
struct SupervisorInputs {
  double t_s = 0;
  bool touching = false;         // the measured force above the threshold, the EE near the face (this tick)
  bool in_contact = false;       // the same, latched over contact_latch_s
  bool contact_lost = false;     // the sensor saw the force drop to zero since the last tick (plant resolution)
  bool motion_done = false;      // the current free-space motion reached its goal
  bool settled = false;          // on the stand-off: pose and velocity within their tolerances
  bool reachable_ahead = false;  // the fixture stays in reach over the capture's horizon
  bool reference_out_of_reach = false;  // the law's reference now beyond the arm's reach (the base recoiled)
  bool closing_too_fast = false; // the relative normal speed above its limit near the face
  bool saturated = false;        // an actuator reported saturation this tick
  bool unsafe = false;           // a commanded torque or rate beyond its safety bound
  bool grasp_ok = false;         // the grasp condition (window, speed, offset) holds
  bool holding = false, missed = false;  // the gripper's switches
  bool rigid_ok = false;         // after the grasp: relative motion low enough to brake
  bool brakes_engaged = false;
};

struct SupervisorLimits {
  int max_retries = 2;             // faults answered by a back-off and a retry; the next one aborts
  double settle_s = 0.5;           // the stand-off's tolerances hold this long before the final approach
  double saturation_s = 0.5;       // saturation this long near the target is a fault
  double rigidise_s = 0.5;         // relative motion low this long before the brakes are commanded
  double reach_dwell_s = 0.5;      // the reach decision (park or approach) must hold this long: the target's
                                   // estimate converges over the first tenths of a second
  bool brakes = false;             // the arm has brakes to command
};

struct Transition {
  double t_s = 0;
  CapturePhase from = CapturePhase::Approach, to = CapturePhase::Approach;
  const char* reason = "";
};

class CaptureSupervisor {
 public:
  static constexpr std::size_t kMaxTransitions = 64;  // the first 64 are recorded; all are counted
  explicit CaptureSupervisor(const SupervisorLimits& limits) : lim_(limits) {}

  // One tick: returns the phase to run now. A phase entered this tick reports entered() true, so the law can
  // re-plan its motion from where its reference is.
  CapturePhase update(const SupervisorInputs& in);
  // The law found its own command unsafe this tick (not finite, or beyond its bound): aborted at once.
  void abort(double t_s, const char* reason);
  CapturePhase phase() const { return phase_; }
  bool entered() const { return entered_; }
  CaptureOutcome outcome() const { return outcome_; }
  const char* reason() const { return reason_; }
  int attempts() const { return attempts_; }  // final approaches begun
  int faults() const { return faults_; }
  bool brakesCommanded() const { return brake_; }
  std::size_t transitionCount() const { return n_transitions_; }
  const Transition& transition(std::size_t i) const { return log_[i]; }
  // The outcome for a run that ended here: a pending capture is `missed`, with what it was doing as the reason.
  CaptureOutcome finalOutcome() const { return outcome_ == CaptureOutcome::Pending ? CaptureOutcome::Missed : outcome_; }
  const char* finalReason() const;

 private:
  void go(double t_s, CapturePhase to, const char* reason);
  void fault(double t_s, const char* reason);
  // update()'s stages: the guards that hold in several phases (an unsafe command, saturation near the target, the
  // reference out of reach; true when one made a transition), then the phase's own transitions.
  bool guard(const SupervisorInputs& in);
  void advance(const SupervisorInputs& in);

  SupervisorLimits lim_;
  CapturePhase phase_ = CapturePhase::Approach;
  bool entered_ = true, brake_ = false;
  CaptureOutcome outcome_ = CaptureOutcome::Pending;
  const char* reason_ = "";
  int attempts_ = 0, faults_ = 0;
  double settled_since_s_ = -1, saturated_since_s_ = -1, rigid_since_s_ = -1, reach_since_s_ = -1;
  bool reachDwelt(double t_s, bool condition);
  std::array<Transition, kMaxTransitions> log_{};
  std::size_t n_transitions_ = 0;
};

}  // namespace ccsim::control
