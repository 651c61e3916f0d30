#include "ccsim/control/trajectory.hpp"

namespace ccsim::control {

Scaling quinticScaling(double t_s, double start_s, double duration_s) {
  const double tau = (t_s - start_s) / duration_s;
  if (tau <= 0) return {0, 0, 0};
  if (tau >= 1) return {1, 0, 0};
  const double t2 = tau * tau, t3 = t2 * tau;
  Scaling sc;
  sc.s = t3 * (10 - 15 * tau + 6 * t2);
  sc.s_dot = 30 * t2 * (1 - 2 * tau + t2) / duration_s;
  sc.s_ddot = 60 * tau * (1 - 3 * tau + 2 * t2) / (duration_s * duration_s);
  return sc;
}

}  // namespace ccsim::control
