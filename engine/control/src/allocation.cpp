#include "ccsim/control/allocation.hpp"

#include <stdexcept>

namespace ccsim::control {

Allocator::Allocator(int rows, int cols) : lu_(rows), ldlt_(rows), AAt_(rows, rows), y_(rows) {
  if (cols < rows) throw std::invalid_argument("allocation: fewer actuators than controlled coordinates");
}

void Allocator::solve(const Eigen::Ref<const Eigen::MatrixXd>& A, const Eigen::VectorXd& b, Eigen::VectorXd& x) {
  if (A.rows() == A.cols()) {
    lu_.compute(A);
    x.noalias() = lu_.solve(b);
  } else {  // minimum norm: x = Aᵀ (A Aᵀ)⁻¹ b, i.e. J̄c* (J̄c*ᵀ J̄c*)⁻¹ Q_contr
    AAt_.noalias() = A * A.transpose();
    ldlt_.compute(AAt_);
    y_.noalias() = ldlt_.solve(b);
    x.noalias() = A.transpose() * y_;
  }
}

HeldWheelAllocator::HeldWheelAllocator(const model::Model& m, Options o)
    : o_(o),
      na_(m.nAngular()),
      nt_(m.nTask()),
      nw_(m.nWheels()),
      nj_(m.nJoints()),
      full_(m.nControlled(), m.nActuators()),
      joints_(m.nTask(), m.nJoints()) {
  q_c_.setZero(m.nActuators());
  held_tau_rw_.setZero(nw_);
  rhs_.setZero(nt_);
  tau_.setZero(nj_);
  tau_sum_.setZero(nj_);
  tau_mean_.setZero(nj_);
}

void HeldWheelAllocator::solve(const Eigen::MatrixXd& A, const Eigen::VectorXd& q_contr, bool spacecraft_tick) {
  if (spacecraft_tick) {
    if (o_.average_hold && hold_ticks_ > 1 && nw_ == na_) {  // one tick a hold (equal rates): allocate in full
      tau_mean_ = tau_sum_ / static_cast<double>(hold_ticks_);
      const double rhs = q_contr(0) - A.row(0).tail(nj_).dot(tau_mean_);
      held_tau_rw_(0) = rhs / A(0, 0);
    } else {
      full_.solve(A, q_contr, q_c_);
      held_tau_rw_ = q_c_.head(nw_);
    }
    tau_sum_.setZero();
    hold_ticks_ = 0;
    if (!o_.joints_every_tick) return;
  }
  rhs_ = q_contr.tail(nt_);
  rhs_.noalias() -= A.bottomLeftCorner(nt_, nw_) * held_tau_rw_;
  joints_.solve(A.bottomRightCorner(nt_, nj_), rhs_, tau_);
  q_c_ << held_tau_rw_, tau_;
  tau_sum_ += tau_;
  ++hold_ticks_;
}

}  // namespace ccsim::control
