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

plant::SpatialDescription withSlosh(double base_mass_kg, double base_inertia_kgm2, double k_Npm) {
  const auto s = test::repoScenario("scenarios/tests/spatial_7joint.yaml");
  plant::SpatialDescription d = plant::describeSpatial(s);
  d.step_s = 1e-3;
  d.base_mass_kg = base_mass_kg;
  d.base_inertia_kgm2 = {base_inertia_kgm2, 0, 0, 0, base_inertia_kgm2, 0, 0, 0, base_inertia_kgm2};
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
  const plant::SpatialDescription d = withSlosh(1e6, 1e6, 0.41);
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

// On the 7-joint system's own 100 kg base (turned about a skew axis), the slosh force is internal: the system's
// momentum holds to the plant's first-order drift (1e-5 of the scale over 5 s at a 100× stiffer spring, many periods;
// measured 4e-7 and 1.4e-6),
// and the base recoils along the slosh's displacement in the base's axes, R_WB (0.02, −0.01, 0), not along W's.
TEST(SpatialSlosh, TheMassMovesAlongTheBasesAxesAndTheMomentumHolds) {
  const plant::SpatialDescription d = withSlosh(100, 10, 41);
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
