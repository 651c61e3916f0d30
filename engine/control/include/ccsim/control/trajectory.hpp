#pragma once
// Rest-to-rest quintic time scaling (paper eq. 57, with the sign fixed: x_d = x_in + S(t)(x_fin − x_in)).
// S rises from 0 to 1 over [start, start + duration] with zero velocity and acceleration at both ends.

namespace ccsim::control {

struct Scaling {
  double s = 0;      // S(t), dimensionless
  double s_dot = 0;  // dS/dt (1/s)
  double s_ddot = 0; // d²S/dt² (1/s²)
};

// Precondition: duration_s > 0. Before start: S = 0; after the end: S = 1 (derivatives zero).
Scaling quinticScaling(double t_s, double start_s, double duration_s);

}  // namespace ccsim::control
