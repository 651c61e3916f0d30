// Fuel slosh on the spatial plant (docs/plant.md, "The spatial plant"): the point mass on its isotropic spring-damper
// at the base's CoM, free along the base's three axes, against the analytic two-body oscillator; its axes are the
// base's; the system's momentum through it.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "ccsim/plant/from_scenario.hpp"
#include "ccsim/plant/spatial.hpp"
#include "oscillation.hpp"
#include "spatial_support.hpp"

using namespace ccsim;
using test::rotation;
using test::vec3;

namespace {

plant::SpatialDescription withSlosh(double base_mass_kg, const plant::Mat3& base_inertia_kgm2, double k_Npm) {
  const auto s = test::repoScenario("scenarios/tests/spatial_7joint.yaml");
  plant::SpatialDescription d = plant::describeSpatial(s);
  d.step_s = 1e-3;
  d.base_mass_kg = base_mass_kg;
  d.base_inertia_kgm2 = base_inertia_kgm2;
  const Eigen::Quaterniond q(Eigen::AngleAxisd(0.8, Eigen::Vector3d(1, -2, 0.5).normalized()));
  d.initial.base_orientation = {q.w(), q.x(), q.y(), q.z()};
  d.slosh = plant::SloshDescription{1.0, k_Npm, 0.02, true, {0.02, -0.01}};
  return d;
}

double rigidMass(const plant::SpatialDescription& d) {  // base + wheels + links, the description's
  double m = d.base_mass_kg;
  for (const auto& w : d.wheels) m += w.mass_kg;
  for (const auto& l : d.links) m += l.inertia.mass_kg;
  return m;
}

}  // namespace

// A 1e6 kg base: the slosh mass (1 kg, the paper's k_s = 0.41 N/m, b_s = 0.02 N s/m) oscillates against the reduced
// mass μ = m M / (m + M) (M the rest of the chaser: included, the rigid base carries its mass less m): each axis of
// the displacement at the damped period 2π / (ω_n √(1 − ζ²)) and the damping ratio b / (2 √(k μ)), within 1 % (the
// plant's 1 ms step against a 9.8 s period; measured 9.81383 s against 9.81388 s, ζ to 4 digits), as the planar
// slosh; z, not displaced, stays at 0.
TEST(SpatialSlosh, EachAxisOscillatesAtTheTwoBodyFrequency) {
  const plant::SpatialDescription d = withSlosh(1e6, {1e6, 0, 0, 0, 1e6, 0, 0, 0, 1e6}, 0.41);
  const auto& sl = *d.slosh;
  const double big_m = rigidMass(d) - sl.mass_kg, mu = sl.mass_kg * big_m / (sl.mass_kg + big_m);
  const double omega_n = std::sqrt(sl.stiffness_Npm / mu), zeta = sl.damping_Nspm / (2 * std::sqrt(sl.stiffness_Npm * mu));
  const double period = 2 * M_PI / (omega_n * std::sqrt(1 - zeta * zeta));
  plant::SpatialPlant p(d);
  ASSERT_TRUE(p.state().has_slosh);
  EXPECT_NEAR(p.state().slosh_displacement_m[0], 0.02, 1e-15);
  std::vector<double> x, y;
  double worst_z = 0;
  const long n = std::lround(4.2 * period / d.step_s);
  for (long k = 0; k < n; ++k) {
    const auto st = p.state();
    x.push_back(st.slosh_displacement_m[0]);
    y.push_back(st.slosh_displacement_m[1]);
    worst_z = std::max(worst_z, std::fabs(st.slosh_displacement_m[2]));
    p.step();
  }
  for (const auto* axis : {&x, &y}) {
    const auto osc = plant::test::measureOscillation(*axis, d.step_s);
    ASSERT_GE(osc.crossings, 8);
    EXPECT_NEAR(osc.period_s / period, 1.0, 0.01);
    EXPECT_NEAR(osc.damping_ratio / zeta, 1.0, 0.01);
    std::printf("spatial slosh: period %.5f s (analytic %.5f), zeta %.5f (analytic %.5f)\n", osc.period_s, period,
                osc.damping_ratio, zeta);
  }
  EXPECT_LT(worst_z, 1e-9);
}

// On a 100 kg base with a full tensor (its principal axes are not the base frame's: the carriages must slide along the
// base frame's axes, not the principal ones), turned about a skew axis, the slosh force is internal: the system's
// momentum holds to the plant's first-order drift (1e-5 of the scale over 5 s at a 100× stiffer spring, many periods;
// measured 4e-7 and 1.4e-6),
// and the base recoils along the slosh's displacement in the base's axes, R_WB (0.02, −0.01, 0), not along W's.
TEST(SpatialSlosh, TheMassMovesAlongTheBasesAxesAndTheMomentumHolds) {
  const plant::SpatialDescription d = withSlosh(100, {10, 3, -2, 3, 14, 1.5, -2, 1.5, 8}, 41);
  plant::SpatialPlant p(d);
  const auto s0 = p.state();
  double dp = 0, dl = 0;
  for (int k = 0; k < 5000; ++k) {
    p.step();
    if (k == 20) {  // early: the base's velocity opposes the slosh's, along the displacement's direction in B
      const auto st = p.state();
      const Eigen::Vector3d dir = rotation(d.initial.base_orientation) * Eigen::Vector3d(0.02, -0.01, 0).normalized();
      const Eigen::Vector3d v_b = vec3(st.base_velocity_mps);
      EXPECT_LT(v_b.normalized().cross(dir).norm(), 0.05) << v_b.transpose();
      EXPECT_GT(v_b.dot(dir), 0);  // the spring pulls the mass back (−x in B), the base towards it (+x)
    }
    const auto st = p.state();
    for (int a = 0; a < 3; ++a) {
      dp = std::max(dp, std::fabs(st.momentum_Ns[a] - s0.momentum_Ns[a]));
      dl = std::max(dl, std::fabs(st.angular_momentum_Nms[a] - s0.angular_momentum_Nms[a]));
    }
  }
  const auto st = p.state();
  EXPECT_LT(dp, 1e-5 * std::max(st.momentum_scale_Ns, 1e-3));
  EXPECT_LT(dl, 1e-5 * std::max(st.angular_momentum_scale_Nms, 1e-3));
  std::printf("spatial slosh: momentum drift %.2e N s, %.2e N m s (scales %.2e, %.2e)\n", dp, dl, st.momentum_scale_Ns,
              st.angular_momentum_scale_Nms);
  EXPECT_THROW((void)p.massMatrix(), std::logic_error);  // the model has no slosh
}

// Without damping (b_s = 0) the slosh trades kinetic energy with its spring's: their sum holds, while the kinetic
// energy alone swings by the spring's ½ k |d0|². Bullet's semi-implicit Euler keeps a nearby quadratic invariant of an
// oscillator, so the true energy oscillates by ~ (ω dt / 2) of the spring's, without growing: at ω = √(k/μ) = 6.4 rad/s
// and 1 ms that is 3.2e-3 of 1.03e-2 J, 3.3e-5 J (measured 3.32e-5 J over 5 s, 5 periods); asserted within 1.2× it.
TEST(SpatialSlosh, KineticPlusSpringEnergyIsConservedWithoutDamping) {
  plant::SpatialDescription d = withSlosh(100, {10, 3, -2, 3, 14, 1.5, -2, 1.5, 8}, 41);
  d.slosh->damping_Nspm = 0;
  d.initial.joint_rate_radps = {0.1, -0.05, 0.08, 0.02, -0.1, 0.06, 0.2};
  plant::SpatialPlant p(d);
  const auto s0 = p.state();
  const double e0 = s0.kinetic_energy_J + s0.slosh_potential_J;
  EXPECT_NEAR(s0.slosh_potential_J, 0.5 * 41 * (0.02 * 0.02 + 0.01 * 0.01), 1e-15);
  double worst = 0, ke_swing = 0;
  for (int k = 0; k < 5000; ++k) {
    p.step();
    const auto st = p.state();
    worst = std::max(worst, std::fabs(st.kinetic_energy_J + st.slosh_potential_J - e0));
    ke_swing = std::max(ke_swing, std::fabs(st.kinetic_energy_J - s0.kinetic_energy_J));
  }
  std::printf("spatial slosh: energy drift %.2e J of %.3g J; the kinetic energy alone swings %.2e J\n", worst, e0,
              ke_swing);
  const double m_rest = rigidMass(d) - d.slosh->mass_kg, mu = d.slosh->mass_kg * m_rest / (d.slosh->mass_kg + m_rest);
  const double omega = std::sqrt(d.slosh->stiffness_Npm / mu);
  EXPECT_LT(worst, 1.2 * 0.5 * omega * d.step_s * s0.slosh_potential_J);
  EXPECT_GT(ke_swing, 10 * worst);  // the test is of the sum: the parts move
}
