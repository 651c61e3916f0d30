#pragma once
// ccc_robust: the CCC against a free-floating target, through to the capture (docs/control.md, "Capture").
// Phases: the quintic path in free space (the CCC's free-space law, eqs. 38–60), a final approach at a set speed
// relative to the target's face, contact with a virtual mass sized against the target's mass, the grasp decision,
// and after the gripper holds, the stabilisation of the stack. The paper's laws (task_law.hpp) are untouched.
//
// Contact (planar), in the target's contact frame (n into the target, t along the face):
//   normal  u_n = a_c·n + (−K_dn (ė_n − v_ref) − F_n + f_d + k_i ∫(f_d − F_n)) / m_n, ė_n = Ḟ_n / k_e in contact,   m_n = ratio · m_t, K_pn = 0, ω_n = √(k_e/m_n),
//           K_dn = 2 ζ ω_n m_n − b_e (the eq. 67–70 design at the smallest mass for that ω: the wall force is f_d);
//   tangent u_t = a_c·t − k_d ė_t − k_p e_t, angle u_θ = α_t − k_d ė_θ − k_p e_θ (unit mass, ccc.contact's ω, ζ);
//   Q_contr = M̄* u + c̄* + J̄e*ᵀ F_ext (the force cancelled, point 16), allocated as eq. 51.
// a_c: the target contact point's acceleration (the estimator's, from the measured force and the believed mass).
// Everything is sized in the constructor; the grasp builds the stack's model once.
#include <Eigen/Dense>
#include <memory>
#include <string>

#include "ccsim/control/controller.hpp"
#include "ccsim/control/fixture.hpp"
#include "ccsim/control/gains.hpp"
#include "ccsim/control/rendezvous.hpp"
#include "ccsim/control/supervisor.hpp"
#include "ccsim/control/task_core.hpp"
#include "ccsim/model/model.hpp"

namespace ccsim::control {

// The designed contact gains along the normal (m_n, K_dn, K_pn = 0) for a believed target mass and contact.
ImpedanceGains robustContactGains(double mass_ratio, double damping_ratio, double target_mass_kg, double k_e,
                                  double b_e);

class CaptureController final : public Controller {
 public:
  explicit CaptureController(const scenario::Scenario& s);
  void update(const ports::SensorReadings& readings, bool spacecraft_tick, ports::ActuatorCommand& out) override;
  const ControlTargets& targets() const override { return targets_; }
  std::string name() const override { return "ccc_robust"; }
  const ImpedanceGains& normalGains() const { return normal_; }
  const CaptureSupervisor* supervisor() const override { return rendezvous_ ? &sup_ : nullptr; }

 private:
  enum Phase { Free = 0, Contact = 1, Grasping = 2, Captured = 3, Missed = 4 };
  // v_approach: the closing speed before the touch; a_kin: the fixture's known kinematic acceleration (rendezvous).
  void contactLaw(const ports::SensorReadings& r, bool touching, double v_approach,
                  const Eigen::Vector2d& a_kin = Eigen::Vector2d::Zero());
  // Rendezvous with the moving fixture, under the supervisor (capture_rendezvous.cpp).
  void rendezvousTick(const ports::SensorReadings& r, bool spacecraft_tick, ports::ActuatorCommand& out);
  void enterPhase(CapturePhase phase, const ports::SensorReadings& r);
  PoseTrack goalFor(CapturePhase phase, const ports::SensorReadings& r) const;
  PoseTrack measuredEe() const;
  bool reachableOver(const ports::SensorReadings& r, double from_s, double to_s, double extra_margin_m = 0) const;
  bool reachableAhead(const ports::SensorReadings& r, CapturePhase phase) const;
  Eigen::Vector2d recoil(const Eigen::Vector2d& ee_p) const;  // the base's predicted displacement, EE at ee_p
  // wheel_torque_Nm: where given, the plan's predicted peak wheel torque (0 without the actuator limits).
  double approachDuration(const ports::SensorReadings& r, double* wheel_torque_Nm = nullptr) const;
  void startApproach(const ports::SensorReadings& r, double fallback_s);  // fallback_s 0: keep the plan if none fits
  // The wheel torque to hold the attitude per unit EE acceleration (x, y, θ) at the measured state, and the peak
  // |τ_rw| an approach over duration_s from the EE as measured would ask for (the actuator limits' sizing).
  Eigen::Vector3d wheelSensitivity() const;
  double approachWheelTorque(const ports::SensorReadings& r, const Eigen::Vector3d& sensitivity,
                             double duration_s) const;
  bool settledOnStandOff(const ports::SensorReadings& r) const;
  void trackLaw(const PoseTrack& ref);
  double authorityForce(const Eigen::Vector2d& p_c, const Eigen::Vector2d& n) const;
  void safeHold(const ports::SensorReadings& r, ports::ActuatorCommand& out);
  // update()'s stages in path mode: the model at the measured state; the safe hold with the abort's targets; the
  // contact from the force, latched (returns whether in contact); the path law's command and its targets.
  void measure(const ports::SensorReadings& r);
  void abortToSafeHold(const ports::SensorReadings& r, ports::ActuatorCommand& out);
  bool detectContact(const ports::SensorReadings& r);
  // A touch at this tick (or none) into the contact latch; returns whether in contact (latched for contact_latch_s).
  bool latchTouch(const ports::SensorReadings& r, bool touching_now);
  // The rendezvous' supervisor inputs at this tick, in phase `before`.
  SupervisorInputs supervisorInputs(const ports::SensorReadings& r, CapturePhase before, bool touching_now,
                                    bool in_contact, double v_glide);
  bool referenceOutOfReach(const ports::SensorReadings& r, CapturePhase before);
  bool rigidOk(const ports::SensorReadings& r) const;
  void pathCommand(ports::ActuatorCommand& out);
  void lockedHold(const ports::SensorReadings& r, bool spacecraft_tick, ports::ActuatorCommand& out);
  void writeCommand(const ports::SensorReadings& r, bool spacecraft_tick, ports::ActuatorCommand& out);
  bool commandUnsafe() const;
  void freeLaw(const ports::SensorReadings& r);
  double faceGap(const ports::SensorReadings& r) const;
  void allocate(const model::Data& d, bool spacecraft_tick) { alloc_.solve(d.Jc_bar_star_T, q_contr_, spacecraft_tick); }
  void startStabilisation(const ports::SensorReadings& r);
  void stabilise(const ports::SensorReadings& r, bool spacecraft_tick, ports::ActuatorCommand& out);

  scenario::System believed_;
  scenario::CaptureSpec capture_;
  scenario::Trajectory path_;
  model::Model model_;
  model::Data data_;
  model::State state_;
  ControlTargets targets_;
  Phase phase_ = Free;
  bool started_ = false, approaching_ = false;
  double theta_b_d_ = 0;
  Eigen::Vector3d x_in_, goal_;
  // Gains.
  ImpedanceGains attitude_, free_, normal_, tangent_;
  double ramp_s_ = 0, rob_authority_ = 0.8, f_ref_ = 0;
  Eigen::Vector2d z_base_ = Eigen::Vector2d::Zero();  // the base CoM, as measured this tick
  double f_d_, threshold_, latch_s_, v_app_, release_s_, gap_m_, k_i_, dt_s_, force_integral_ = 0, target_mass_kg_, target_inertia_kgm2_;
  bool use_target_accel_, force_rate_, have_prev_force_ = false;
  double k_e_ = 0, prev_force_n_ = 0;
  Eigen::Vector2d contact_point_T_, contact_normal_T_;
  double contact_angle_offset_;
  // Contact detection and the grasp condition.
  double last_touch_s_ = -1, streak_start_s_ = -1;
  double normal_speed_ = 0, tangential_offset_ = 0;  // EE relative to the contact point, from the last contact law
  // Per tick.
  Eigen::VectorXd z_, z_dot_, v_q_, u_, q_contr_, force_, x_d_;
  Eigen::VectorXd e_;
  HeldWheelAllocator alloc_;
  mutable Allocator wheel_alloc_;                    // wheelSensitivity()'s solves, sized once
  mutable Eigen::VectorXd wheel_rhs_, wheel_x_;
  // After the grasp: the stack's model (the target on the last link, as believed) and the EE pose relative to the
  // base to hold (from the grasp's to the hold pose's), tracked with the MBPD structure on the stack's dynamics.
  std::unique_ptr<model::Model> stack_;
  std::unique_ptr<model::Data> stack_data_;
  Eigen::Vector3d rel_grasp_, rel_hold_, rel_v0_ = Eigen::Vector3d::Zero();
  ImpedanceGains stabilise_;
  double grasp_s_ = 0;
  // Rendezvous (controller.rendezvous, controller.supervisor).
  bool rendezvous_ = false, blend_started_ = false, replanned_ = false, path_aborted_ = false;
  scenario::RendezvousSpec rv_;
  scenario::SupervisorSpec sv_;
  FixtureModel fixture_;
  ArmReach reach_;
  CaptureSupervisor sup_;
  MovingGoalBlend blend_;
  double target_radius_m_ = 0, recoil_ratio_ = 0;
  int over_threshold_ticks_ = 0;
  // Rigidised: the locked stack's base block of M_q and its factorisation (sized once), the held wheel torque.
  Eigen::MatrixXd mbb_;
  Eigen::LDLT<Eigen::MatrixXd> mbb_ldlt_;
  Eigen::VectorXd unit_rw_;
  double locked_tau_rw_ = 0;  // consecutive ticks with the force above the threshold, wherever the EE is
};

}  // namespace ccsim::control
