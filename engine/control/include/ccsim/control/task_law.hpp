#pragma once
// The paper's task-space laws on the reduced Euler-angle dynamics (eq. 34):
//   MBPD (eqs. 81–84), classical impedance (85–90) and Coordinated Compliant Control (38–49, 66–76),
// with the allocation of eq. 51 and a zero-order-hold multi-rate scheme (docs/control.md).
//
// Sign convention (paper-notes points 5 and 16): F_ext is the force the EE exerts ON THE TARGET,
// positive when pressing, in the world frame, as the wrist F/T sensor reports it. The model's
// J̄e*ᵀ acts on the force applied on the EE, which is −F_ext.
#include <Eigen/Dense>
#include <memory>
#include <string>

#include "ccsim/control/controller.hpp"
#include "ccsim/control/gains.hpp"
#include "ccsim/control/task_core.hpp"
#include "ccsim/model/model.hpp"

namespace ccsim::control {

enum class TaskLaw { Mbpd, Impedance, Ccc };

// ForceCompensation and Allocator: task_core.hpp.

// What controller.* sets for a task-space law, the same in the plane and in 3-D (spatial_task_law.hpp).
struct TaskLawParams {
  TaskLaw law = TaskLaw::Ccc;
  ImpedanceGains attitude;        // eqs. 53–54 (CCC), or the law's own gains on the attitude row
  ImpedanceGains free;            // EE gains in free space (MBPD: unit-mass PD; impedance: eq. 87–90)
  ImpedanceGains contact;         // CCC: EE gains in contact (eqs. 67–70)
  double desired_force_N = 1;     // f_d (eq. 66)
  double a1 = 1e12, a2 = 1e-12;   // eq. 75
  double contact_threshold_N = 0; // measured |F| at or below this counts as no contact (noise; point 7)
  bool exact_force = false;       // scale F_des by (K_p + k_e)/k_e so the wall force is f_d (point 6)
  double design_k_e_Npm = 1e6;    // the contact stiffness the controller believes (for exact_force)
  ForceCompensation compensation = ForceCompensation::Cancel;
  // ẍ_e,d^c: 0 as written (the target's acceleration is not measured), or the acceleration the measured
  // contact force gives the free target, F_ext / m_t (point 17). target_mass_kg <= 0: as written.
  double target_mass_kg = 0;
};

// The parameters of the scenario's task law (controller.law mbpd, impedance or ccc; throws std::invalid_argument for
// another): its gains from controller.* against the believed contact (k_e, b_e), and for target_acceleration:
// from_force the believed target's mass.
TaskLawParams taskLawParams(const scenario::Scenario& s, double k_e_Npm, double b_e_Nspm, double target_mass_kg);

struct TaskLawConfig : TaskLawParams {
  // Path (eq. 57, sign fixed): x_e,d = x_in + S(t)(x_fin − x_in), x_in measured at the first tick.
  double path_start_s = 0, path_duration_s = 1;
  Eigen::VectorXd ee_goal;        // x_fin: planar [x, y, θ]
  // Contact target x_e,d^c (eq. 63): the target's contact point and normal, in the target frame.
  Eigen::Vector2d contact_point_T = Eigen::Vector2d::Zero();
  Eigen::Vector2d contact_normal_T = Eigen::Vector2d::UnitY();  // into the target
  double contact_angle_offset_rad = 0;  // θ_e,d^c = θ_t + offset (the EE keeps its approach angle)
};

class TaskSpaceController final : public Controller {
 public:
  TaskSpaceController(model::Model model, TaskLawConfig config, std::string name);
  void update(const ports::SensorReadings& readings, bool spacecraft_tick, ports::ActuatorCommand& out) override;
  const ControlTargets& targets() const override { return targets_; }
  std::string name() const override { return name_; }

  // The last tick's reduced-space command Q_contr (eq. 38) and acceleration command u (eq. 40).
  const Eigen::VectorXd& qContr() const { return core_.qContr(); }
  const Eigen::VectorXd& u() const { return core_.u(); }
  const model::Data& modelData() const { return data_; }

 private:
  model::Model model_;
  model::Data data_;
  TaskLawConfig cfg_;
  std::string name_;
  ControlTargets targets_;
  bool started_ = false;
  Eigen::VectorXd x_in_;
  double theta_b_d_ = 0;
  model::State state_;
  Eigen::VectorXd z_, z_dot_, z_d_, z_d_dot_, z_d_ddot_, force_, f_des_, v_q_;
  TaskCore core_;  // e, u, Q_contr and the allocation (dimension-generic)
};

// Builds a task-space law from the scenario (controller.law = mbpd, impedance or ccc).
std::unique_ptr<Controller> makeTaskSpaceController(const scenario::Scenario& s);


}  // namespace ccsim::control
