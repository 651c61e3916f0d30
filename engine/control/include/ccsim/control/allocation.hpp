#pragma once
// Eq. 51's allocation, J̄c*ᵀ Q_c = Q_contr, and its multi-rate form (docs/control.md point 11): the wheel torque
// solved on the spacecraft ticks and held between, the joints solved every manipulator tick against the held wheel.
// Workspace sized once: no allocation per solve.
#include <Eigen/Dense>

#include "ccsim/model/model.hpp"

namespace ccsim::control {

// Solves A x = b with A = J̄c*ᵀ (rows: controlled coordinates, columns: actuators): the plain inverse
// when square, the minimum-norm solution J̄c* (J̄c*ᵀ J̄c*)⁻¹ Q_contr when actuators outnumber the
// controlled coordinates (eq. 51, paper-notes point 4).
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

// Q_c = [τ_rw, τ] with the wheel torque held between spacecraft ticks. On a spacecraft tick τ_rw comes from the full
// solve, or with `average_hold` (one wheel per angular axis) from the wheel row against the mean of the joint torques
// over the hold that ends (ccc_robust.wheel_torque_hold: average). Between them, the EE rows are solved for τ with
// τ_rw held. `joints_every_tick`: the joints are solved against the held τ_rw on the spacecraft ticks too, instead
// of taking the full solve's τ (equal up to rounding; ccc_robust does, the paper's laws do not).
class HeldWheelAllocator {
 public:
  struct Options {
    bool average_hold = false;
    bool joints_every_tick = false;
  };
  HeldWheelAllocator(const model::Model& m, Options o);
  void solve(const Eigen::MatrixXd& A, const Eigen::VectorXd& q_contr, bool spacecraft_tick);
  const Eigen::VectorXd& qC() const { return q_c_; }

 private:
  Options o_;
  int na_, nt_, nw_, nj_;
  long hold_ticks_ = 0;
  Eigen::VectorXd q_c_, held_tau_rw_, rhs_, tau_, tau_sum_, tau_mean_;
  Allocator full_, joints_;
};

}  // namespace ccsim::control
