#pragma once
// Gain design from (ζ, ω_n) specifications (paper eqs. 53–54, 58–60, 66–70, 83–84, 87–90) and the
// blending weights of eq. 75. Scalars: every gain matrix of the paper is a multiple of the identity.

namespace ccsim::control {

// A second-order error behaviour m ë + k_d ė + k_p e = input.
struct ImpedanceGains {
  double m_d = 1;   // desired inertia (kg, or kg m² for rotations)
  double k_d = 0;   // N s/m
  double k_p = 0;   // N/m
};

// eqs. 53–54 and 83–84: a unit-mass PD, K_d = 2ζω_n, K_p = ω_n².
ImpedanceGains pdGains(double zeta, double wn_radps);

// eqs. 58–60: free-space impedance with an arbitrary m_d > 0: K_d = 2ζω_n m_d, K_p = ω_n² m_d.
ImpedanceGains freeSpaceGains(double zeta, double wn_radps, double m_d);

// eq. 70: the smallest m_d that keeps K_d and K_p non-negative against a k_e, b_e contact.
double minimumContactMass(double zeta, double wn_radps, double k_e_Npm, double b_e_Nspm);

// eqs. 67–69 (and 87–90 with factor 2): m_d = factor · m_d,min, K_d = 2ζω_n m_d − b_e, K_p = ω_n² m_d − k_e.
// Precondition: factor >= 1 (else the gains go negative).
ImpedanceGains contactGains(double zeta, double wn_radps, double k_e_Npm, double b_e_Nspm, double mass_factor);

// eq. 75: w1 → 1 and w2 → 0 at zero force; w1 → 0 and w2 → 1 as soon as the force is non-zero.
double blendFree(double force_norm_N, double a1);
double blendContact(double force_norm_N, double a2);

// The steady contact force the contact-phase closed loop m_d δ̈ + (K_d + b_e) δ̇ + (K_p + k_e) δ = f_d
// settles to against a wall that does not move: f_d · k_e / (K_p + k_e) (docs/control.md, point 6).
double steadyWallForce(const ImpedanceGains& contact, double f_d_N, double k_e_Npm);

}  // namespace ccsim::control
