// The flexible panel on the spatial plant (docs/plant.md, "The panel in 3-D"), dynamically: on a 1e6 kg base (the
// clamp) its three lowest modes against the plate's cantilever — the flatwise and the edgewise bending (Euler–
// Bernoulli) and the twist (St Venant) — each excited alone, the others staying still; its geometry at t = 0 on a base
// turned about a skew axis; and on the 7-joint chaser's 100 kg base, the system's momentum through the panel's motion.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>

#include "ccsim/plant/from_scenario.hpp"
#include "ccsim/plant/spatial.hpp"
#include "ccsim/scenario/panel_truss_limits.hpp"
#include "oscillation.hpp"
#include "spatial_support.hpp"
#include "spatial_truss.hpp"
#include "truss_matrices.hpp"

using namespace ccsim;
using test::rotation;
using test::vec3;

namespace {

constexpr double kBeta1L = 1.8751040687119611;  // the cantilever's first root of cos βL cosh βL = −1

// The paper's panel (Table II; E scaled) on the 7-joint chaser, its base turned about a skew axis, the panel's axis
// and normal skew in the base: nothing lines up with W's or B's axes.
plant::SpatialDescription withPanel(double base_mass_kg, double e_factor, double step_s) {
  plant::SpatialDescription d = plant::describeSpatial(test::repoScenario("scenarios/tests/spatial_7joint.yaml"));
  d.step_s = step_s;
  if (base_mass_kg > 0) {
    d.base_mass_kg = base_mass_kg;
    d.base_inertia_kgm2 = {base_mass_kg, 0, 0, 0, base_mass_kg, 0, 0, 0, base_mass_kg};
  }
  const Eigen::Quaterniond q(Eigen::AngleAxisd(0.8, Eigen::Vector3d(1, -2, 0.5).normalized()));
  d.initial.base_orientation = {q.w(), q.x(), q.y(), q.z()};
  const Eigen::Vector3d axis = Eigen::Vector3d(-1, 0.2, 0.1).normalized();
  const Eigen::Vector3d normal = axis.cross(Eigen::Vector3d(0.3, 0.4, 1)).normalized();
  plant::SpatialPanelDescription p;
  p.youngs_modulus_Pa = 15.0e6 * e_factor;
  p.poisson_ratio = 0.3;
  p.density_kgpm3 = 2700;
  p.length_m = 0.75;
  p.thickness_m = 0.002;
  p.height_m = 0.3;
  p.bays = 10;
  p.chord_spacing_m = 0.02;
  p.mount_B_m = {-0.3, 0.1, 0.2};
  p.axis_B = {axis.x(), axis.y(), axis.z()};
  p.normal_B = {normal.x(), normal.y(), normal.z()};
  d.panel = p;
  return d;
}

double flatwiseF1(const plant::SpatialPanelDescription& p) {
  const double ei = p.youngs_modulus_Pa * p.height_m * std::pow(p.thickness_m, 3) / 12;
  return kBeta1L * kBeta1L / (2 * M_PI) *
         std::sqrt(ei / (p.density_kgpm3 * p.height_m * p.thickness_m * std::pow(p.length_m, 4)));
}
double edgewiseF1(const plant::SpatialPanelDescription& p) { return flatwiseF1(p) * p.height_m / p.thickness_m; }
// St Venant: f = sqrt(GJ / (ρ I_p)) / (4 L), I_p = H W (H² + W²) / 12 the section's polar moment.
double torsionF1(const plant::SpatialPanelDescription& p) {
  const double gj = p.youngs_modulus_Pa / (2 * (1 + p.poisson_ratio)) *
                    scenario::plateTorsionConstant_m4(p.height_m, p.thickness_m);
  const double rho_ip = p.density_kgpm3 * p.height_m * p.thickness_m *
                        (p.height_m * p.height_m + p.thickness_m * p.thickness_m) / 12;
  return std::sqrt(gj / rho_ip) / (4 * p.length_m);
}

struct ModeRun {
  plant::test::Oscillation mode;
  double other_peak = 0;  // the largest of the two other readings (deflection in m, twist in rad × H/2)
};

// Steps the plant for `periods` of f and measures reading `which` (0 flatwise, 1 edgewise, 2 twist).
ModeRun runMode(const plant::SpatialDescription& d, int which, double f_Hz, double periods) {
  plant::SpatialPlant p(d);
  std::vector<double> x;
  ModeRun out;
  const long n = std::lround(periods / f_Hz / d.step_s);
  const double half_h = d.panel->height_m / 2;
  for (long k = 0; k < n; ++k) {
    p.step();
    const auto st = p.state();
    const double r[3] = {st.panel_tip_deflection_m, st.panel_tip_edgewise_m, st.panel_tip_twist_rad * half_h};
    x.push_back(r[which]);
    for (int o = 0; o < 3; ++o)
      if (o != which) out.other_peak = std::max(out.other_peak, std::fabs(r[o]));
  }
  out.mode = plant::test::measureOscillation(x, d.step_s);
  return out;
}

// Reading `which` over 3.2 periods at the reference frequency f_Hz: every zero crossing there, its frequency within
// `tolerance` of f_Hz, the other two readings under 1 % of its peak. Prints what it measured.
void expectModeAt(const plant::SpatialDescription& d, int which, double f_Hz, double tolerance, const char* label) {
  const auto run = runMode(d, which, f_Hz, 3.2);
  const double rel = 1 / (run.mode.period_s * f_Hz) - 1;
  std::printf("%s: f = %.6f Hz against %.6f Hz, rel %+.3e; peaks %.3e -> %.3e, others %.1e\n", label,
              1 / run.mode.period_s, f_Hz, rel, run.mode.first_peak, run.mode.last_peak, run.other_peak);
  EXPECT_GE(run.mode.crossings, 6) << label;
  EXPECT_NEAR(rel, 0, tolerance) << label;
  EXPECT_LT(run.other_peak, 0.01 * run.mode.first_peak) << label;
}

}  // namespace

// At t = 0 the truss is the undeformed plate, placed by the mount, the axis and the normal in the turned base: the tip
// station's centre L along the axis from the mount (1e-12 m), its edge nodes ±H/2 along normal × axis, its centre nodes
// ±d/2 along the normal; no deflection, no spring energy.
TEST(SpatialPanel, StartsAsTheUndeformedPlateOnTheBase) {
  const auto d = withPanel(0, 1, 1e-3);
  plant::SpatialPlant p(d);
  const auto st = p.state();
  ASSERT_TRUE(st.has_panel);
  const auto& pn = *d.panel;
  ASSERT_EQ(st.panel_nodes_m.size(), static_cast<std::size_t>(4 * (pn.bays + 1)));
  const Eigen::Matrix3d R_WB = rotation(st.base.orientation);
  const Eigen::Vector3d x = R_WB * vec3(pn.axis_B), z = R_WB * vec3(pn.normal_B), y = z.cross(x);
  const Eigen::Vector3d tip = vec3(st.base.position_m) + R_WB * vec3(pn.mount_B_m) + pn.length_m * x;
  const std::size_t t = 4 * static_cast<std::size_t>(pn.bays);
  EXPECT_LT((vec3(st.panel_nodes_m[t + 0]) - (tip + pn.height_m / 2 * y)).norm(), 1e-12);
  EXPECT_LT((vec3(st.panel_nodes_m[t + 1]) - (tip - pn.height_m / 2 * y)).norm(), 1e-12);
  EXPECT_LT((vec3(st.panel_nodes_m[t + 2]) - (tip + pn.chord_spacing_m / 2 * z)).norm(), 1e-12);
  EXPECT_LT((vec3(st.panel_nodes_m[t + 3]) - (tip - pn.chord_spacing_m / 2 * z)).norm(), 1e-12);
  EXPECT_NEAR(st.panel_tip_deflection_m, 0, 1e-12);
  EXPECT_NEAR(st.panel_tip_edgewise_m, 0, 1e-12);
  EXPECT_NEAR(st.panel_tip_twist_rad, 0, 1e-12);
  EXPECT_NEAR(st.panel_potential_J, 0, 1e-20);
}

// Flatwise, on the clamp: the first bending frequency Euler–Bernoulli's within 1 % (the truss's lumped masses: −0.3 %
// at 10 bays, as the planar truss's; the 1 ms implicit step: −(ω dt)²/3 ≈ 2e-6) over 3.2 periods of a stiff panel (E ×
// 100, 0.428 Hz), with every zero crossing, and the edgewise deflection and the twist under 1 % of the flatwise peak
// (a plate's modes are uncoupled; the truss's are by its symmetry).
TEST(SpatialPanel, FlatwiseBendingHasEulerBernoullisFrequency) {
  auto d = withPanel(1e6, 100, 1e-3);
  d.panel->initial_tip_velocity_mps = 0.01;
  expectModeAt(d, 0, flatwiseF1(*d.panel), 0.01, "flatwise against Euler-Bernoulli");
}

// The truss's lowest edgewise mode (Hz): the generalised eigenproblem K φ = ω² M φ of the clamped truss
// (truss_matrices.hpp), the lowest mode whose tip moves mostly along y.
double trussEdgewiseF1(const plant::SpatialPanelDescription& p) {
  const auto t = plant::detail::designSpatialTruss({p.youngs_modulus_Pa, p.poisson_ratio, p.density_kgpm3, p.length_m,
                                                   p.thickness_m, p.height_m, p.bays, p.chord_spacing_m});
  const auto truss = plant::test::clampedTruss(t);
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(truss.K, Eigen::MatrixXd(truss.m.asDiagonal()));
  const auto tip = truss.K.rows() - 12;
  for (Eigen::Index i = 0; i < es.eigenvalues().size(); ++i) {
    Eigen::Vector3d u = Eigen::Vector3d::Zero();
    for (int r = 0; r < 4; ++r) u += es.eigenvectors().col(i).segment<3>(tip + 3 * r).cwiseAbs();
    if (u.y() > u.x() && u.y() > u.z()) return std::sqrt(es.eigenvalues()(i)) / (2 * M_PI);
  }
  return 0;
}

// The first cantilever frequency (Hz) of a Timoshenko beam (bending stiffness EI, shear stiffness κGA, mass ρA and
// rotary inertia ρI a metre), independently of the truss: 400 two-node elements, w and θ linear, the shear strain
// taken at each element's middle (no shear locking), lumped masses; converged to ~1e-5.
double timoshenkoF1(double ei, double kga, double rho_a, double rho_i, double length_m) {
  const int n = 400;
  const double l = length_m / n;
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  Eigen::VectorXd m(2 * n);
  for (int node = 1; node <= n; ++node) {
    const double share = node == n ? 0.5 : 1.0;
    m(2 * (node - 1)) = share * rho_a * l;
    m(2 * (node - 1) + 1) = share * rho_i * l;
  }
  for (int e = 0; e < n; ++e) {  // element e between nodes e and e + 1 (node 0 clamped): [w_a, θ_a, w_b, θ_b]
    Eigen::Matrix4d k = Eigen::Matrix4d::Zero();
    k(1, 1) = k(3, 3) = ei / l;
    k(1, 3) = k(3, 1) = -ei / l;
    const Eigen::Vector4d g(-1 / l, -0.5, 1 / l, -0.5);  // the shear strain (w_b − w_a)/l − (θ_a + θ_b)/2
    k += kga * l * g * g.transpose();
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) {
        const int gr = 2 * (e + r / 2) + r % 2 - 2, gc = 2 * (e + c / 2) + c % 2 - 2;
        if (gr >= 0 && gc >= 0) K(gr, gc) += k(r, c);
      }
  }
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(K, Eigen::MatrixXd(m.asDiagonal()));
  return std::sqrt(es.eigenvalues()(0)) / (2 * M_PI);
}

// Edgewise, the paper's panel itself, against two references. The truss's own lowest edgewise mode (its modal analysis
// above) within 0.5 % (the implicit 1 ms step: −(ω dt)²/3 = −4e-4; the zero crossings of a decaying signal): Bullet's
// soft body, its anchors and the spring force step the truss as designed. And the plate's physics: the panel is only
// 2.5 times as long as it is wide, so its edgewise bending is Timoshenko's (the shear κ G W H, the rotary inertia
// ρ W H³/12), within 1 % (the truss's lumped masses: −0.3 %, as the flatwise); Euler–Bernoulli (6.42 Hz, H/W = 150
// times the flatwise) would be 10.7 % off. The step's numerical damping takes ζ ≈ ω dt / 2 ≈ 0.02, so 3.2 periods.
TEST(SpatialPanel, EdgewiseBendingHasTimoshenkosFrequency) {
  auto d = withPanel(1e6, 1, 1e-3);
  d.panel->initial_edgewise_tip_velocity_mps = 0.01;
  const auto& p = *d.panel;
  const double f = trussEdgewiseF1(p);
  ASSERT_GT(f, 0);
  const double W = p.thickness_m, H = p.height_m, E = p.youngs_modulus_Pa, G = E / (2 * (1 + p.poisson_ratio));
  const double timoshenko = timoshenkoF1(E * W * H * H * H / 12, scenario::kRectangleShearCoefficient * G * W * H,
                                         p.density_kgpm3 * W * H, p.density_kgpm3 * W * H * H * H / 12, p.length_m);
  std::printf("edgewise: the truss's mode %.6f Hz, Timoshenko %.6f Hz, Euler-Bernoulli %.6f Hz\n", f, timoshenko,
              edgewiseF1(p));
  expectModeAt(d, 1, f, 0.005, "edgewise against the truss's mode");
  expectModeAt(d, 1, timoshenko, 0.01, "edgewise against Timoshenko");
}

// Twist, a stiff panel (E × 100: 2.05 Hz): the first torsion frequency St Venant's within 1 % (the lumped stations:
// sin(π/4N)/(π/4N) − 1 = −1e-3 at 10 bays; warping, which St Venant leaves out, is nil in the truss's section).
TEST(SpatialPanel, TwistHasStVenantsFrequency) {
  auto d = withPanel(1e6, 100, 1e-3);
  d.panel->initial_tip_twist_rate_radps = 0.05;
  expectModeAt(d, 2, torsionF1(*d.panel), 0.01, "twist against St Venant");
}

// On the 7-joint chaser's own 100 kg base, drifting and turning, the paper's panel excited all three ways: the system's
// linear and angular momentum (every node a point mass in the totals) hold within 1e-4 of their scales over 3 s (the
// planar panel's tolerance), after the anchors' first step. What remains is the anchor coupling's steady drift (as the
// planar panel's, docs/plant.md): second order in the step (at least 3× smaller at half the step; measured 3.99×
// linearly, 3.33× angularly, 3.83× the two relative drifts summed) and
// proportional to the stiffness of the members at the root. The base feels the panel: its rate differs from the same
// chaser's without the panel by more than 1e-5 rad/s.
TEST(SpatialPanel, TheSystemsMomentumHoldsThroughThePanelsMotion) {
  double drift[2] = {0, 0};
  for (const int halving : {0, 1}) {
    auto d = withPanel(0, 1, halving ? 5e-4 : 1e-3);
    d.initial.base_velocity_mps = {0.01, -0.005, 0.002};
    d.initial.base_angular_velocity_W_radps = {0.01, -0.02, 0.015};
    d.panel->initial_tip_velocity_mps = 0.02;
    d.panel->initial_edgewise_tip_velocity_mps = 0.005;
    d.panel->initial_tip_twist_rate_radps = 0.05;
    auto rigid_d = d;
    rigid_d.panel.reset();
    plant::SpatialPlant p(d), rigid(rigid_d);
    p.step();
    rigid.step();
    const auto s0 = p.state();  // after the anchors' first step (as the planar panel's test)
    double dp = 0, dl = 0, base_rate_gap = 0;
    const long n = std::lround(3.0 / d.step_s);
    for (long k = 1; k < n; ++k) {
      p.step();
      rigid.step();
      const auto st = p.state(), sr = rigid.state();
      for (int a = 0; a < 3; ++a) {
        dp = std::max(dp, std::fabs(st.momentum_Ns[a] - s0.momentum_Ns[a]));
        dl = std::max(dl, std::fabs(st.angular_momentum_Nms[a] - s0.angular_momentum_Nms[a]));
        base_rate_gap = std::max(base_rate_gap, std::fabs(st.base_angular_velocity_W_radps[a] -
                                                          sr.base_angular_velocity_W_radps[a]));
      }
    }
    const auto st = p.state();
    std::printf("spatial panel, dt %.1e s: momentum drift %.2e N s, %.2e N m s (scales %.2e, %.2e); base rate vs "
                "rigid %.2e rad/s\n", d.step_s, dp, dl, st.momentum_scale_Ns, st.angular_momentum_scale_Nms,
                base_rate_gap);
    EXPECT_LT(dp, 1e-4 * st.momentum_scale_Ns);
    EXPECT_LT(dl, 1e-4 * st.angular_momentum_scale_Nms);
    EXPECT_GT(base_rate_gap, 1e-5);
    drift[halving] = dp / st.momentum_scale_Ns + dl / st.angular_momentum_scale_Nms;
  }
  EXPECT_GT(drift[0] / drift[1], 3.0);
}
