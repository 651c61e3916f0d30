#include "ccsim/estimation/axis_filter.hpp"

#include <Eigen/Dense>
#include <cmath>

namespace ccsim::estimation {

void AxisFilter::init(double p, double v, double var_p, double var_v, double q, double q_d, bool angle) {
  x_ << p, v, 0;
  P_.setZero();
  P_(0, 0) = var_p;
  P_(1, 1) = var_v;
  q_ = q;
  q_d_ = q_d;
  angle_ = angle;
}

void AxisFilter::predict(double a, double T) {
  const double h = 0.5 * T * T;
  x_(0) += x_(1) * T + (a + x_(2)) * h;
  x_(1) += (a + x_(2)) * T;
  Eigen::Matrix3d F;
  F << 1, T, h, 0, 1, T, 0, 0, 1;
  P_ = F * P_ * F.transpose();
  // White acceleration (density q) on [p, v], a random walk (density q_d) on d.
  P_(0, 0) += q_ * T * T * T / 3;
  P_(0, 1) += q_ * h;
  P_(1, 0) += q_ * h;
  P_(1, 1) += q_ * T;
  P_(2, 2) += q_d_ * T;
}

void AxisFilter::measure(int row, double innovation, double r) {
  const double s = P_(row, row) + r;
  const Eigen::Vector3d k = P_.col(row) / s;
  x_ += k * innovation;
  P_ -= k * P_.row(row);
  P_ = (0.5 * (P_ + P_.transpose())).eval();  // keep it symmetric against round-off (eval: no aliasing)
}

void AxisFilter::measurePosition(double z, double r) {
  double innovation = z - x_(0);
  if (angle_) innovation = std::remainder(innovation, 2 * M_PI);
  measure(0, innovation, r);
}

void AxisFilter::measureVelocity(double z, double r) { measure(1, z - x_(1), r); }

}  // namespace ccsim::estimation
