// Gain design and blending against the paper's worked numbers (paper-notes.md) and their definitions.
#include <gtest/gtest.h>

#include <cmath>

#include "ccsim/control/gains.hpp"
#include "ccsim/control/trajectory.hpp"

using namespace ccsim::control;

TEST(Gains, ContactPhaseWorkedNumbers) {
  // k_e = 10^6 N/m, b_e = 100 N s/m, ω = 7.5 rad/s, ζ = 1 (paper Sec. IV; paper-notes.md):
  // m_d,min = max(10^6 / 56.25, 100 / 15) = 17 777.8 kg, m_d = 2 m_d,min.
  EXPECT_NEAR(minimumContactMass(1.0, 7.5, 1e6, 100), 1e6 / 56.25, 1e-9);
  const ImpedanceGains g = contactGains(1.0, 7.5, 1e6, 100, 2.0);
  EXPECT_NEAR(g.m_d, 35555.555555555555, 1e-8);
  EXPECT_NEAR(g.k_d, 2 * 7.5 * 35555.555555555555 - 100, 1e-6);  // ≈ 533 233 N s/m
  EXPECT_NEAR(g.k_d, 533233.33, 0.01);
  EXPECT_NEAR(g.k_p, 1e6, 1e-6);                                 // ω² m_d − k_e = 2 k_e − k_e
  // The designed closed loop m_d δ̈ + (K_d + b_e) δ̇ + (K_p + k_e) δ has ω_n = 7.5 and ζ = 1.
  EXPECT_NEAR(std::sqrt((g.k_p + 1e6) / g.m_d), 7.5, 1e-12);
  EXPECT_NEAR((g.k_d + 100) / (2 * std::sqrt((g.k_p + 1e6) * g.m_d)), 1.0, 1e-12);
}

TEST(Gains, DampingBoundWinsForSoftContacts) {
  // With k_e small, b_e / (2ζω) is the larger bound of eq. 70.
  EXPECT_DOUBLE_EQ(minimumContactMass(1.0, 7.5, 10.0, 100.0), 100.0 / 15.0);
  const ImpedanceGains g = contactGains(1.0, 7.5, 10.0, 100.0, 1.0);
  EXPECT_NEAR(g.k_d, 0.0, 1e-12);
  EXPECT_GT(g.k_p, 0.0);
  EXPECT_THROW(contactGains(1.0, 7.5, 1e6, 100, 0.5), std::invalid_argument);
}

TEST(Gains, FreeSpaceAndPd) {
  const ImpedanceGains pd = pdGains(1.0, 0.6);  // eqs. 83–84, 53–54
  EXPECT_DOUBLE_EQ(pd.m_d, 1.0);
  EXPECT_DOUBLE_EQ(pd.k_d, 1.2);
  EXPECT_DOUBLE_EQ(pd.k_p, 0.36);
  const ImpedanceGains f = freeSpaceGains(1.0, 0.6, 3.0);  // eqs. 58–60
  EXPECT_DOUBLE_EQ(f.k_d / f.m_d, pd.k_d);
  EXPECT_DOUBLE_EQ(f.k_p / f.m_d, pd.k_p);
  EXPECT_THROW(freeSpaceGains(1.0, 0.6, 0.0), std::invalid_argument);
}

TEST(Gains, SteadyWallForceIsHalfTheDesiredForceWithTwiceTheMinimumMass) {
  // paper-notes point 6: f_ss = f_d k_e / (K_p + k_e) = f_d k_e / (ω² m_d) = f_d / 2 when m_d = 2 k_e / ω².
  const ImpedanceGains g = contactGains(1.0, 7.5, 1e6, 100, 2.0);
  EXPECT_NEAR(steadyWallForce(g, 1.0, 1e6), 0.5, 1e-12);
}

TEST(Blending, SwitchesAtAnyNonZeroForce) {
  const double a1 = 1e12, a2 = 1e-12;
  EXPECT_EQ(blendFree(0.0, a1), 1.0);
  EXPECT_EQ(blendContact(0.0, a2), 0.0);
  // The F/T noise level σ = 0.0077 N already switches to contact gains (paper-notes point 7).
  EXPECT_LT(blendFree(0.0077, a1), 1e-9);
  EXPECT_GT(blendContact(0.0077, a2), 1 - 1e-9);
  EXPECT_NEAR(blendContact(1e-12, a2), 0.5, 1e-15);
}

TEST(Quintic, RestToRestAndDerivatives) {
  const double t0 = 0.5, T = 8.0;
  EXPECT_EQ(quinticScaling(0.0, t0, T).s, 0.0);
  EXPECT_EQ(quinticScaling(t0 + T + 1, t0, T).s, 1.0);
  EXPECT_NEAR(quinticScaling(t0 + T / 2, t0, T).s, 0.5, 1e-15);
  for (double t : {t0, t0 + T}) {  // zero velocity and acceleration at both ends
    EXPECT_NEAR(quinticScaling(t, t0, T).s_dot, 0.0, 1e-15);
    EXPECT_NEAR(quinticScaling(t, t0, T).s_ddot, 0.0, 1e-15);
  }
  // Derivatives against central differences (h = 1e-5: truncation ~h² S''' ≈ 1e-11, rounding ~ε/h ≈ 1e-11).
  const double h = 1e-5;
  for (double t = t0 + 0.3; t < t0 + T; t += 0.7) {
    const auto a = quinticScaling(t - h, t0, T), b = quinticScaling(t + h, t0, T), m = quinticScaling(t, t0, T);
    EXPECT_NEAR(m.s_dot, (b.s - a.s) / (2 * h), 1e-9);
    EXPECT_NEAR(m.s_ddot, (b.s_dot - a.s_dot) / (2 * h), 1e-9);
  }
}

