#pragma once
// Telemetry's `phase` codes (docs/outputs.md): what the capture law (ccc_robust) and its supervisor report each tick,
// and what the log, the captions and the figures read back. 0–4 are the capture law's own phases; the paper's laws
// write 0 (free space) and 1 (contact).
namespace ccsim::ports {

enum class CapturePhase : int {
  Approach = 0,       // free-space motion to the stand-off (the path)
  Contact = 1,
  Grasping = 2,       // the close command sent
  Captured = 3,       // the gripper holds; stabilisation
  Missed = 4,         // closed on nothing
  StandOff = 5,       // on the stand-off, moving with the fixture, settling
  FinalApproach = 6,  // closing along the fixture's normal
  BackOff = 7,        // retreating to the stand-off after a fault
  Waiting = 8,        // parked clear of the target until the fixture comes into reach
  Aborted = 9,        // attitude held, arm clear: no further attempt
  Rigidised = 10,     // captured, the arm's brakes engaged
};
inline constexpr int kLastCapturePhase = 10;

inline const char* phaseName(CapturePhase p) {
  switch (p) {
    case CapturePhase::Approach: return "approach";
    case CapturePhase::Contact: return "contact";
    case CapturePhase::Grasping: return "grasping";
    case CapturePhase::Captured: return "captured";
    case CapturePhase::Missed: return "missed";
    case CapturePhase::StandOff: return "stand-off";
    case CapturePhase::FinalApproach: return "final approach";
    case CapturePhase::BackOff: return "back-off";
    case CapturePhase::Waiting: return "waiting";
    case CapturePhase::Aborted: return "aborted";
    case CapturePhase::Rigidised: return "rigidised";
  }
  return "?";
}

}  // namespace ccsim::ports
