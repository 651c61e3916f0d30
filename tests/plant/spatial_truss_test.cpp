// The spatial panel's truss, statically: its linear stiffness matrix (truss_matrices.hpp), the root station clamped,
// and tip loads solved for, against the plate's cantilever (Euler–Bernoulli bending both
// ways, St Venant torsion); and its mass and the section's moment of inertia against the plate's.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>

#include "spatial_truss.hpp"
#include "truss_matrices.hpp"

using ccsim::plant::detail::designSpatialTruss;
using ccsim::plant::detail::SpatialTruss;
using ccsim::plant::detail::SpatialTrussParameters;

namespace {

// The paper's panel (Table II) with ν = 0.3.
SpatialTrussParameters paperPanel(int bays) { return {15.0e6, 0.3, 2700, 0.75, 0.002, 0.3, bays, 0.02}; }

// The tip station's displacements under the load f (one 3-vector a node, tip station only), the root clamped.
Eigen::VectorXd solveTipLoad(const SpatialTruss& t, const std::array<Eigen::Vector3d, 4>& tip_load) {
  const auto truss = ccsim::plant::test::clampedTruss(t);
  const auto free = truss.K.rows();
  Eigen::VectorXd f = Eigen::VectorXd::Zero(free);
  for (int r = 0; r < 4; ++r) f.segment<3>(free - 12 + 3 * r) = tip_load[static_cast<std::size_t>(r)];
  return truss.K.ldlt().solve(f).tail(12);  // E+, E−, C+, C− of the tip station
}

}  // namespace

// A tip force F shared by the four tip nodes: Timoshenko's w = F L³ / (3 EI) (1 − 1/(4N²)) + F L / (κ G A) — the chord
// forces are constant within a bay, so the curvature is the moment at each bay's middle: Σ (L − x_mid)² l =
// L³/3 (1 − 1/(4N²)); the diagonals carry the plate's shear. Flatwise (along z, where the shear adds 5.5e-6) and
// edgewise (along y, the shear 12.5 % of the bending part: the panel is 2.5 times as long as it is wide), within 1e-4
// (measured 1.5e-5 at most: the section's distortion under loads on its nodes, its members 10 times the bays'); so
// every correction of the design shows, down to the face diagonals' share of the edgewise bending (9.6e-4 of it;
// without their share of the flatwise bending the truss is 8.7 % stiff at 10 bays).
TEST(SpatialTruss, CantileverTipDeflectionIsThePlatesBothWays) {
  for (const int bays : {10, 20}) {
    const auto p = paperPanel(bays);
    const auto t = designSpatialTruss(p);
    const double L = p.length_m, F = 1e-3;
    const double midpoint = 1.0 - 1.0 / (4.0 * bays * bays);
    for (const int axis : {1, 2}) {
      std::array<Eigen::Vector3d, 4> load;
      for (auto& v : load) v = Eigen::Vector3d::Unit(axis) * (F / 4);
      const auto u = solveTipLoad(t, load);
      double w = 0;
      for (int r = 0; r < 4; ++r) w += u(3 * r + axis) / 4;
      const double EI = axis == 2 ? t.flatwise_EI_Nm2 : t.edgewise_EI_Nm2;
      const double expected = F * L * L * L / (3 * EI) * midpoint + F * L / t.shear_GA_N;
      std::printf("N = %d, %s: tip %.6e m, expected %.6e m, rel %+.2e\n", bays, axis == 2 ? "flatwise" : "edgewise", w,
                  expected, w / expected - 1);
      EXPECT_NEAR(w / expected, 1.0, 1e-4) << bays << " bays, axis " << axis;
    }
  }
}

// A tip torque T, as forces ±T/H along z on the edge nodes: the twist T L / GJ exactly (uniform torsion, a
// warping-free section), read from the edge nodes; within 1e-4 for the section's distortion under the concentrated
// couple (measured 2.2e-6).
TEST(SpatialTruss, CantileverTipTwistIsStVenants) {
  for (const int bays : {10, 20}) {
    const auto p = paperPanel(bays);
    const auto t = designSpatialTruss(p);
    const double T = 1e-4;
    std::array<Eigen::Vector3d, 4> load;
    load[0] = Eigen::Vector3d(0, 0, T / p.height_m);
    load[1] = Eigen::Vector3d(0, 0, -T / p.height_m);
    load[2] = load[3] = Eigen::Vector3d::Zero();
    const auto u = solveTipLoad(t, load);
    const double twist = (u(2) - u(5)) / p.height_m;
    const double expected = T * p.length_m / t.torsion_GJ_Nm2;
    std::printf("N = %d, torsion: tip twist %.6e rad, expected %.6e rad, rel %+.2e\n", bays, twist, expected,
                twist / expected - 1);
    EXPECT_NEAR(twist / expected, 1.0, 1e-4) << bays << " bays";
    // A pure twist: no bending of the tip.
    EXPECT_NEAR((u(2) + u(5)) / 2, 0.0, 1e-9 * std::fabs(u(2)));
  }
}

// Mass ρ L W H exactly; each station's moment of inertia about the axis the plate's m (H² + W²) / 12; the section's
// centroid on the axis.
TEST(SpatialTruss, MassAndSectionInertiaAreThePlates) {
  const auto p = paperPanel(10);
  const auto t = designSpatialTruss(p);
  double mass = 0;
  for (const double m : t.masses_kg) mass += m;
  EXPECT_NEAR(mass, p.density_kgpm3 * p.length_m * p.thickness_m * p.height_m, 1e-15);
  for (int i = 0; i <= p.bays; ++i) {
    double m = 0, Ix = 0, y = 0, z = 0;
    for (int r = 0; r < 4; ++r) {
      const auto k = static_cast<std::size_t>(4 * i + r);
      m += t.masses_kg[k];
      Ix += t.masses_kg[k] * (t.nodes_P_m[k][1] * t.nodes_P_m[k][1] + t.nodes_P_m[k][2] * t.nodes_P_m[k][2]);
      y += t.masses_kg[k] * t.nodes_P_m[k][1];
      z += t.masses_kg[k] * t.nodes_P_m[k][2];
    }
    EXPECT_NEAR(Ix, m * (p.height_m * p.height_m + p.thickness_m * p.thickness_m) / 12, 1e-15);
    EXPECT_EQ(y, 0.0);
    EXPECT_EQ(z, 0.0);
  }
}

TEST(SpatialTruss, RefusesWhatNoTrussCanBe) {
  auto p = paperPanel(10);
  p.chord_spacing_m = 0.2;  // beyond H / 2
  EXPECT_THROW(designSpatialTruss(p), std::invalid_argument);
  p = paperPanel(10);
  p.thickness_m = 0.5;  // thicker than high
  EXPECT_THROW(designSpatialTruss(p), std::invalid_argument);
  p = paperPanel(1);  // one bay of 0.75 m across 0.3 m: the torsion diagonals alone are too stiff in bending
  EXPECT_THROW(designSpatialTruss(p), std::invalid_argument);
  p = paperPanel(10);
  p.poisson_ratio = 0.5;
  EXPECT_THROW(designSpatialTruss(p), std::invalid_argument);
}
