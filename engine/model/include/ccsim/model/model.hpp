#pragma once
// The controller's own rigid-body model of a floating-base space manipulator (paper Sec. II):
// a base, N_rw reaction wheels and an N_m-joint serial arm of revolute joints. No Bullet, no GL.
//
// Model vs data (Pinocchio's Model/Data): an immutable Model built once from a Description, a
// preallocated Data workspace per user, algorithms as free functions. No heap allocation per call
// once Data is constructed.
//
// Conventions (docs/model.md):
// - World frame W inertial. Base frame B at the base CoM. Each link frame L_i has its origin at joint i.
// - Generalized velocity (eq. 4): v_q = [v_b, ω_b, q̇_rw, q̇]. v_b: base CoM velocity in W; ω_b: base angular
//   velocity in W; q̇_rw: wheel rates relative to the base; q̇: relative joint rates.
//   Spatial: v_b ∈ R³, ω_b ∈ R³ (nv = 6 + N_rw + N_m). Planar (motion in the W x–y plane):
//   v_b = [ẋ, ẏ], ω_b = θ̇_b (nv = 3 + N_rw + N_m).
// - EE twist (eq. 7): [v_e; ω_e] = J_e v_q, v_e the EE point's velocity in W, ω_e in W.
//   Task dimension: 6 spatial, 3 planar ([ẋ_e, ẏ_e, θ̇_e]).
// - Generalized forces: Q_act = [0, 0, τ_rw, τ] (thrusters off), Q_ext = J_eᵀ F_ext with F_ext the
//   force (and moment) applied ON the EE, in W.
#include <Eigen/Dense>
#include <array>
#include <memory>
#include <vector>

namespace ccsim::model {

enum class Dimension { Planar, Spatial };

struct BodyInertia {
  double mass_kg = 0;
  Eigen::Vector3d com_m = Eigen::Vector3d::Zero();          // in the body's frame
  Eigen::Matrix3d inertia_kgm2 = Eigen::Matrix3d::Zero();   // about the CoM, body-frame axes
};

struct WheelDescription {
  Eigen::Vector3d axis_B = Eigen::Vector3d::UnitZ();        // spin axis, unit, base frame
  Eigen::Vector3d position_B = Eigen::Vector3d::Zero();     // wheel CoM in the base frame
  double mass_kg = 0;                                       // 0 allowed (its mass counted in the base)
  double spin_inertia_kgm2 = 0;                             // about the spin axis, > 0
  double transverse_inertia_kgm2 = 0;                       // about any axis ⟂ spin through its CoM
};

struct LinkDescription {
  // Joint i's frame relative to the parent frame (base B for i = 0, else L_{i-1}) at q_i = 0.
  Eigen::Vector3d joint_position_parent_m = Eigen::Vector3d::Zero();
  Eigen::Matrix3d joint_rotation_parent = Eigen::Matrix3d::Identity();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();          // revolute axis in L_i (unit)
  BodyInertia inertia;                                      // CoM and inertia in L_i
};

struct Description {
  Dimension dimension = Dimension::Planar;
  BodyInertia base;                                         // base.com_m must be zero (B is at the CoM)
  std::vector<WheelDescription> wheels;
  std::vector<LinkDescription> links;
  Eigen::Vector3d ee_position_last_m = Eigen::Vector3d::Zero();    // EE point in the last link frame
  Eigen::Matrix3d ee_rotation_last = Eigen::Matrix3d::Identity();  // EE frame in the last link frame
};

// Planar descriptions must keep everything in the plane: every axis along z, positions with z = 0,
// rotations about z. build() checks the description and throws std::invalid_argument naming the problem.
class Model {
 public:
  static Model build(const Description& d);
  const Description& description() const { return d_; }
  Dimension dimension() const { return d_.dimension; }
  int nv() const { return nv_; }                // size of v_q
  int nBase() const { return n_base_; }         // 3 planar (ẋ, ẏ, θ̇) or 6 spatial (v, ω)
  int nLinear() const { return n_lin_; }        // 2 planar or 3 spatial: the v_b block
  int nAngular() const { return n_ang_; }       // 1 planar or 3 spatial: the ω_b block
  int nWheels() const { return static_cast<int>(d_.wheels.size()); }
  int nJoints() const { return static_cast<int>(d_.links.size()); }
  int nTask() const { return n_lin_ + n_ang_; } // EE task: 3 planar, 6 spatial
  int nControlled() const { return n_ang_ + nTask(); }       // v_cont = [ω_b, v_e, ω_e] (eq. 1)
  int nActuators() const { return nWheels() + nJoints(); }   // Q_c = [τ_rw, τ] (eq. 2)
  double totalMass() const { return total_mass_; }

 private:
  Description d_;
  int nv_ = 0, n_base_ = 0, n_lin_ = 0, n_ang_ = 0;
  double total_mass_ = 0;
};

// A configuration and velocity. Planar: position_W.z() = 0 and R_WB a rotation about z.
struct State {
  Eigen::Vector3d p_WB = Eigen::Vector3d::Zero();           // base CoM in W
  Eigen::Quaterniond q_WB = Eigen::Quaterniond::Identity(); // base orientation
  Eigen::Vector3d v_WB = Eigen::Vector3d::Zero();           // base CoM velocity in W
  Eigen::Vector3d omega_W = Eigen::Vector3d::Zero();        // base angular velocity in W
  Eigen::VectorXd q_rw, qd_rw;                              // wheel angles and rates (relative to base)
  Eigen::VectorXd q, qd;                                    // joint angles and rates

  // The planar state of the paper's emulator: base (x, y, θ), rates; wheel and joint vectors.
  static State planar(double x, double y, double theta, double vx, double vy, double omega,
                      const Eigen::VectorXd& q_rw, const Eigen::VectorXd& qd_rw, const Eigen::VectorXd& q,
                      const Eigen::VectorXd& qd);
  // In place, without allocating (the controllers' and the estimator's per-tick update from their readings): the
  // planar base pose and rates, the wheel rates and the joint angles and rates; the wheel angles are left as they are.
  // q_rw, qd_rw, q, qd must already have the sizes of the given vectors.
  void setPlanar(double x, double y, double theta, double vx, double vy, double omega,
                 const std::vector<double>& wheel_rates, const std::vector<double>& joint_angles,
                 const std::vector<double>& joint_rates);
  // The same for a spatial state: the base's CoM position and velocity (W), its attitude (w, x, y, z; normalised), its
  // angular velocity in its own axes (turned into W by the attitude, as a gyro reports it).
  void setSpatial(const std::array<double, 3>& p_W, const std::array<double, 4>& q_wxyz,
                  const std::array<double, 3>& v_W, const std::array<double, 3>& omega_B,
                  const std::vector<double>& wheel_rates, const std::vector<double>& joint_angles,
                  const std::vector<double>& joint_rates);
  Eigen::VectorXd velocity(const Model& m) const;           // v_q in the ordering above
  void setVelocity(const Model& m, const Eigen::VectorXd& v_q);
};

// Everything one evaluation computes, preallocated by Data(model).
struct Data {
  explicit Data(const Model& m);
  // Kinematics.
  std::vector<Eigen::Isometry3d> T_WL;          // each link frame in W
  std::vector<Eigen::Vector3d> p_W_com;         // each link's CoM in W
  std::vector<Eigen::Isometry3d> T_WW;          // each wheel's frame in W: origin at its CoM, base axes turned
                                                // by q_rw about the spin axis
  Eigen::Isometry3d T_WE;                       // EE frame in W
  Eigen::Vector3d p_WE;                         // EE point in W
  double ee_angle_rad = 0;                      // planar: EE x axis angle from W x
  // Dynamics in joint space (eq. 3): M_q v̇_q + c_q = Q.
  Eigen::MatrixXd M_q;                          // nv × nv, symmetric positive definite
  Eigen::VectorXd c_q;                          // nv: Coriolis, centrifugal and gyroscopic terms
  Eigen::MatrixXd J_e;                          // nTask × nv (eq. 11)
  Eigen::VectorXd Jdot_e_v;                     // nTask: J̇_e v_q, the EE acceleration at v̇_q = 0
  // Reduced Euler-angle form (eqs. 26–37) in v̄_cont = [θ̇_b, v_e, θ̇_e]:
  //   M̄* d/dt v̄_cont + c̄* = J̄c*ᵀ Q_c + J̄e*ᵀ F_ext.
  Eigen::MatrixXd M_bar_star;                   // nControlled × nControlled
  Eigen::VectorXd c_bar_star;                   // nControlled
  Eigen::MatrixXd Jc_bar_star_T;                // nControlled × nActuators
  Eigen::MatrixXd Je_bar_star_T;                // nControlled × nTask
  // Euler angles used by the reduced form (planar: the angles themselves; spatial: ZYX, docs/model.md).
  Eigen::VectorXd theta_b, theta_e;             // nAngular each
  Eigen::VectorXd theta_b_dot, theta_e_dot;
  // Workspace for the algorithms (not part of the contract).
  struct Work;
  std::shared_ptr<Work> work;
};

// The ZYX Euler angles [φ, θ, ψ] of a rotation, R = Rz(ψ) Ry(θ) Rx(φ): the spatial reduced form's angles (theta_b,
// theta_e), for a law that measures a frame's orientation itself.
Eigen::Vector3d eulerZyx(const Eigen::Matrix3d& R);
// Its inverse: R = Rz(ψ) Ry(θ) Rx(φ) of euler = [φ, θ, ψ] (roll, pitch, yaw about W's x, y, z).
Eigen::Matrix3d rotationZyx(const Eigen::Vector3d& euler);
// The ZYX Euler angles' rates of a frame at angles `euler` turning at omega_W (world axes): θ̇ = E(θ)⁻¹ ω
// (docs/model.md; singular at ±90° of pitch).
Eigen::Vector3d eulerZyxRates(const Eigen::Vector3d& euler, const Eigen::Vector3d& omega_W);

// Forward kinematics only (T_WL, p_W_com, T_WE, p_WE, ee_angle_rad).
void forwardKinematics(const Model& m, Data& d, const State& s);
// Kinematics, M_q, c_q, J_e and J̇_e v_q at the state.
void computeDynamics(const Model& m, Data& d, const State& s);
// computeDynamics plus the reduced Euler-angle form. Needs nJoints() >= nTask() (throws std::invalid_argument),
// and, spatially, Euler pitch angles away from ±90° (E singular there).
void computeReduced(const Model& m, Data& d, const State& s);
// The reduced dynamics in the controlled velocities themselves, v_cont = [ω_b, v_e, ω_e] (eq. 26 before the Euler
// step of eqs. 31–37: E* = I): the same M_bar_star, c_bar_star, Jc_bar_star_T and Je_bar_star_T fields, with no
// singular pitch. The spatial laws' attitude error on the quaternion works in these (docs/control.md); theta_* are not set.
void computeReducedTwist(const Model& m, Data& d, const State& s);
// The same outputs by the paper's route (eqs. 13–30: J_x, Cartesian M_x, c_x, Schur elimination of [v_b, q̇_rw]);
// slower, kept as the reference the direct route is tested against.
void computeReducedViaCartesian(const Model& m, Data& d, const State& s);
// v̇_q from M_q v̇_q + c_q = [0, 0, τ_rw, τ] + J_eᵀ F_ext (computeDynamics first). F_ext may be empty (zero).
Eigen::VectorXd forwardDynamics(const Model& m, Data& d, const State& s, const Eigen::VectorXd& tau_rw,
                                const Eigen::VectorXd& tau, const Eigen::VectorXd& F_ext);
// Total linear momentum (W) and angular momentum about the W origin, summed body by body.
struct Momentum {
  Eigen::Vector3d linear_Ns = Eigen::Vector3d::Zero();
  Eigen::Vector3d angular_Nms = Eigen::Vector3d::Zero();
};
Momentum momentum(const Model& m, Data& d, const State& s);
// Sum of the bodies' kinetic energies, body by body (independent of M_q).
double kineticEnergy(const Model& m, Data& d, const State& s);

}  // namespace ccsim::model
