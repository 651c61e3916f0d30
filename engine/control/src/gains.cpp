#include "ccsim/control/gains.hpp"

#include <algorithm>
#include <stdexcept>

namespace ccsim::control {

ImpedanceGains pdGains(double zeta, double wn) { return {1.0, 2 * zeta * wn, wn * wn}; }

ImpedanceGains freeSpaceGains(double zeta, double wn, double m_d) {
  if (!(m_d > 0)) throw std::invalid_argument("free-space desired mass must be positive");
  return {m_d, 2 * zeta * wn * m_d, wn * wn * m_d};  // eqs. (58)–(60)
}

double minimumContactMass(double zeta, double wn, double k_e, double b_e) {
  return std::max(k_e / (wn * wn), b_e / (2 * zeta * wn));  // eq. (70)
}

ImpedanceGains contactGains(double zeta, double wn, double k_e, double b_e, double mass_factor) {
  if (!(mass_factor >= 1)) throw std::invalid_argument("contact desired-mass factor must be >= 1");
  const double m_d = mass_factor * minimumContactMass(zeta, wn, k_e, b_e);
  return {m_d, 2 * zeta * wn * m_d - b_e, wn * wn * m_d - k_e};  // eqs. (67)–(69)
}

double blendFree(double f, double a1) { return (1 - f / a1) / (1 + a1 * f); }    // eq. (75)
double blendContact(double f, double a2) { return f / (f + a2); }               // eq. (75)

double steadyWallForce(const ImpedanceGains& c, double f_d, double k_e) { return f_d * k_e / (c.k_p + k_e); }

}  // namespace ccsim::control
