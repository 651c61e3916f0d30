#include "ccsim/control/supervisor.hpp"

namespace ccsim::control {

const char* outcomeName(CaptureOutcome o) {
  switch (o) {
    case CaptureOutcome::Pending: return "pending";
    case CaptureOutcome::Captured: return "captured";
    case CaptureOutcome::Missed: return "missed";
    case CaptureOutcome::Aborted: return "aborted";
  }
  return "?";
}

void CaptureSupervisor::go(double t_s, CapturePhase to, const char* reason) {
  if (n_transitions_ < kMaxTransitions) log_[n_transitions_] = Transition{t_s, phase_, to, reason};
  ++n_transitions_;
  phase_ = to;
  entered_ = true;
  settled_since_s_ = saturated_since_s_ = reach_since_s_ = -1;
}

// Whether `condition` has held for reach_dwell_s up to t_s (restarted whenever it fails).
bool CaptureSupervisor::reachDwelt(double t_s, bool condition) {
  if (!condition) {
    reach_since_s_ = -1;
    return false;
  }
  if (reach_since_s_ < 0) reach_since_s_ = t_s;
  return t_s - reach_since_s_ >= lim_.reach_dwell_s;
}

// A fault before the grasp: back off to the stand-off and retry, or abort once the retries are spent.
void CaptureSupervisor::fault(double t_s, const char* reason) {
  ++faults_;
  if (faults_ > lim_.max_retries) {
    outcome_ = CaptureOutcome::Aborted;
    reason_ = reason;
    go(t_s, CapturePhase::Aborted, reason);
  } else {
    go(t_s, CapturePhase::BackOff, reason);
  }
}

void CaptureSupervisor::abort(double t_s, const char* reason) {
  if (phase_ == CapturePhase::Aborted) return;
  outcome_ = CaptureOutcome::Aborted;
  reason_ = reason;
  go(t_s, CapturePhase::Aborted, reason);
}

CapturePhase CaptureSupervisor::update(const SupervisorInputs& in) {
  entered_ = false;
  if (!guard(in)) advance(in);
  return phase_;
}

bool CaptureSupervisor::guard(const SupervisorInputs& in) {
  const double t = in.t_s;
  const bool pre_grasp = phase_ == CapturePhase::Approach || phase_ == CapturePhase::StandOff ||
                         phase_ == CapturePhase::FinalApproach || phase_ == CapturePhase::Contact ||
                         phase_ == CapturePhase::BackOff || phase_ == CapturePhase::Waiting;
  if (pre_grasp && in.unsafe) {
    outcome_ = CaptureOutcome::Aborted;
    reason_ = "a commanded torque or rate beyond its safety bound";
    go(t, CapturePhase::Aborted, reason_);
    return true;
  }
  // Saturation near the target (stand-off to contact) for longer than saturation_s is a fault.
  const bool near = phase_ == CapturePhase::StandOff || phase_ == CapturePhase::FinalApproach ||
                    phase_ == CapturePhase::Contact;
  if (near && in.saturated) {
    if (saturated_since_s_ < 0) saturated_since_s_ = t;
    if (t - saturated_since_s_ >= lim_.saturation_s) {
      fault(t, "actuator saturation near the target");
      return true;
    }
  } else if (!in.saturated) {
    saturated_since_s_ = -1;
  }
  // The reference leaving the arm's reach: from a free-space motion, park (its goal is kept in reach); from the
  // park itself, abort to the safe hold; from the final approach or contact, a fault.
  if (in.reference_out_of_reach) {
    switch (phase_) {
      case CapturePhase::Approach:
      case CapturePhase::StandOff:
      case CapturePhase::BackOff:
        go(t, CapturePhase::Waiting, "the reference leaving the arm's reach");
        return true;
      case CapturePhase::Waiting:
        outcome_ = CaptureOutcome::Aborted;
        reason_ = "the park leaving the arm's reach";
        go(t, CapturePhase::Aborted, reason_);
        return true;
      case CapturePhase::FinalApproach:
      case CapturePhase::Contact:
        fault(t, "the fixture leaving the arm's reach");
        return true;
      default:
        break;
    }
  }
  return false;
}

void CaptureSupervisor::advance(const SupervisorInputs& in) {
  const double t = in.t_s;
  switch (phase_) {
    case CapturePhase::Approach:
      if (in.touching) fault(t, "a touch before the final approach");
      else if (reachDwelt(t, !in.reachable_ahead)) go(t, CapturePhase::Waiting, "the fixture out of reach");
      else if (in.motion_done) go(t, CapturePhase::StandOff, "on the stand-off");
      break;
    case CapturePhase::StandOff:
      if (in.touching) fault(t, "a touch on the stand-off");
      else if (reachDwelt(t, !in.reachable_ahead)) go(t, CapturePhase::Waiting, "the fixture leaving reach");
      else if (in.settled) {
        if (settled_since_s_ < 0) settled_since_s_ = t;
        if (t - settled_since_s_ >= lim_.settle_s) {
          ++attempts_;
          go(t, CapturePhase::FinalApproach, "settled on the stand-off");
        }
      } else {
        settled_since_s_ = -1;
      }
      break;
    case CapturePhase::FinalApproach:
      if (in.in_contact) go(t, CapturePhase::Contact, "touch");
      else if (!in.reachable_ahead) fault(t, "the fixture leaving reach during the final approach");
      else if (in.closing_too_fast) fault(t, "the closing speed above its limit");
      break;
    case CapturePhase::Contact:
      if (in.holding) {
        outcome_ = CaptureOutcome::Captured;
        go(t, CapturePhase::Captured, "the gripper holds");
      } else if (in.contact_lost || !in.in_contact) {
        fault(t, "contact lost before the grasp");
      } else if (in.grasp_ok) {
        go(t, CapturePhase::Grasping, "contact held for the capture window");
      }
      break;
    case CapturePhase::Grasping:
      if (in.holding) {
        outcome_ = CaptureOutcome::Captured;
        go(t, CapturePhase::Captured, "the gripper holds");
      } else if (in.missed) {
        outcome_ = CaptureOutcome::Missed;
        reason_ = "the gripper closed on nothing";
        go(t, CapturePhase::Missed, reason_);
      }
      break;
    case CapturePhase::BackOff:
      if (in.motion_done) go(t, CapturePhase::StandOff, "back on the stand-off");
      break;
    case CapturePhase::Waiting:
      if (in.touching) fault(t, "a touch while waiting");
      else if (reachDwelt(t, in.reachable_ahead)) go(t, CapturePhase::Approach, "the fixture coming into reach");
      break;
    case CapturePhase::Captured:
      if (!lim_.brakes) break;
      if (in.rigid_ok) {
        if (rigid_since_s_ < 0) rigid_since_s_ = t;
        if (t - rigid_since_s_ >= lim_.rigidise_s) brake_ = true;
      } else if (!brake_) {
        rigid_since_s_ = -1;
      }
      if (brake_ && in.brakes_engaged) go(t, CapturePhase::Rigidised, "the brakes engaged");
      break;
    case CapturePhase::Missed:
    case CapturePhase::Aborted:
    case CapturePhase::Rigidised:
      break;
  }
}

const char* CaptureSupervisor::finalReason() const {
  if (outcome_ != CaptureOutcome::Pending) return reason_;
  switch (phase_) {
    case CapturePhase::Approach: return "the run ended during the approach";
    case CapturePhase::StandOff: return "the run ended on the stand-off";
    case CapturePhase::FinalApproach: return "the run ended during the final approach";
    case CapturePhase::Contact: return "the run ended in contact, before the grasp";
    case CapturePhase::Grasping: return "the run ended while the gripper closed";
    case CapturePhase::BackOff: return "the run ended during a back-off";
    case CapturePhase::Waiting: return "the run ended waiting for the fixture to come into reach";
    default: return "";
  }
}

}  // namespace ccsim::control
