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
#include "ccsim/model/model.hpp"

namespace ccsim::control {

enum class TaskLaw { Mbpd, Impedance, Ccc };

// How eq. 38's contact-force term is applied. Cancel: + J̄e*ᵀ F_ext, which removes the contact force
// from the reduced dynamics as eq. 26 requires (the default). Literal: − J̄e*ᵀ F_ext as printed, which
// with F_ext the force on the target counts the contact force twice. None: no feed-forward.
enum class ForceCompensation { Cancel, Literal, None };

struct TaskLawConfig {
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
  // Path (eq. 57, sign fixed): x_e,d = x_in + S(t)(x_fin − x_in), x_in measured at the first tick.
  double path_start_s = 0, path_duration_s = 1;
  Eigen::VectorXd ee_goal;        // x_fin: planar [x, y, θ]
  // Contact target x_e,d^c (eq. 63): the target's contact point and normal, in the target frame.
  Eigen::Vector2d contact_point_T = Eigen::Vector2d::Zero();
  Eigen::Vector2d contact_normal_T = Eigen::Vector2d::UnitY();  // into the target
  double contact_angle_offset_rad = 0;  // θ_e,d^c = θ_t + offset (the EE keeps its approach angle)
};

// Solves A x = b with A = J̄c*ᵀ (rows: controlled coordinates, columns: actuators): the plain inverse
// when square, the minimum-norm solution J̄c* (J̄c*ᵀ J̄c*)⁻¹ Q_contr when actuators outnumber the
// controlled coordinates (eq. 51, paper-notes point 4). Workspace sized once: no allocation per solve.
class Allocator {
 public:
  Allocator(int rows, int cols);
  void solve(const Eigen::Ref<const Eigen::MatrixXd>& A, const Eigen::VectorXd& b, Eigen::VectorXd& x);

 private:
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
  Eigen::LDLT<Eigen::MatrixXd> ldlt_;
  Eigen::MatrixXd AAt_;
  Eigen::VectorXd y_;
};

class TaskSpaceController final : public Controller {
 public:
  TaskSpaceController(model::Model model, TaskLawConfig config, std::string name);
  void update(const ports::SensorReadings& readings, bool spacecraft_tick, ports::ActuatorCommand& out) override;
  const ControlTargets& targets() const override { return targets_; }
  std::string name() const override { return name_; }

  // The last tick's reduced-space command Q_contr (eq. 38) and acceleration command u (eq. 40).
  const Eigen::VectorXd& qContr() const { return q_contr_; }
  const Eigen::VectorXd& u() const { return u_; }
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
  Eigen::VectorXd z_, z_dot_, z_d_, z_d_dot_, z_d_ddot_, e_, e_dot_, u_, q_contr_, q_c_, force_, f_des_;
  Eigen::VectorXd held_tau_rw_, v_q_, rhs_, tau_;
  Allocator full_alloc_, joint_alloc_;
};

// The system as the controller believes it: the scenario's rigid system with conditions.uncertainty applied
// (base mass and inertia factors, CoM offset, contact k_e and b_e factors).
scenario::System believedSystem(const scenario::Scenario& s);

// Builds a task-space law from the scenario (controller.law = mbpd, impedance or ccc).
std::unique_ptr<Controller> makeTaskSpaceController(const scenario::Scenario& s);


}  // namespace ccsim::control
