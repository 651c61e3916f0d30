// The system's momentum and kinetic energy, for the conservation checks.
#include "detail.hpp"

namespace ccsim::model {

Momentum momentum(const Model& m, Data& d, const State& s) {
  poses(m, d, s);
  velocities(m, d, s);
  const Data::Work& w = *d.work;
  Momentum h;
  for (int b = 0; b < w.nb; ++b) {
    const auto bu = static_cast<std::size_t>(b);
    const Vector3d p = w.mass[bu] * w.v_com[bu];
    h.linear_Ns += p;
    h.angular_Nms += w.p_com[bu].cross(p) + w.I_W[bu] * w.omega[bu];
  }
  return h;
}

double kineticEnergy(const Model& m, Data& d, const State& s) {
  poses(m, d, s);
  velocities(m, d, s);
  const Data::Work& w = *d.work;
  double T = 0;
  for (int b = 0; b < w.nb; ++b) {
    const auto bu = static_cast<std::size_t>(b);
    T += 0.5 * w.mass[bu] * w.v_com[bu].squaredNorm() + 0.5 * w.omega[bu].dot(w.I_W[bu] * w.omega[bu]);
  }
  return T;
}

}  // namespace ccsim::model
