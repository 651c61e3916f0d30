// `ccsim inspect` against independent truth: Bullet's mass matrix of the same system and state, and
// finite differences of closed-form forward kinematics.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "ccsim/plant/plant.hpp"
#include "ccsim/plant/from_scenario.hpp"
#include "ccsim/scenario/load.hpp"
#include "ccsim/scenario/tree.hpp"
#include "run_ccsim.hpp"
#include "test_support.hpp"

using namespace ccsim;
using ccsim::test::runCcsim;
using ccsim::test::sourcePath;
using ccsim::test::TempDir;

namespace {

const double kX = 0.1, kY = 0.2, kTh = 0.1, kQ[3] = {0.3, -0.9, 0.5};

std::string stateJson() {
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "{\"base\": {\"position\": [%.17g, %.17g], \"angle\": %.17g, \"velocity\": [0.01, -0.02],"
                " \"angular_velocity\": 0.03},\n \"wheels\": {\"angle\": [0.3], \"rate\": [2.0]},\n"
                " \"joints\": {\"angle\": [%.17g, %.17g, %.17g], \"rate\": [0.1, 0.2, -0.1]}}\n",
                kX, kY, kTh, kQ[0], kQ[1], kQ[2]);
  return buf;
}

std::vector<double> numbersOf(const scenario::Node& n) {
  std::vector<double> v;
  for (const auto& x : n.items) v.push_back(std::stod(x.scalar));
  return v;
}

std::vector<std::vector<double>> matrix(const scenario::Node& n) {
  std::vector<std::vector<double>> m;
  for (const auto& row : n.items) m.push_back(numbersOf(row));
  return m;
}

// EE from Table I geometry alone (q = 0 along the base +y, joint 1 at r0, link i spanning r_i + l_i).
std::array<double, 3> fk(double x, double y, double th, const double q[3]) {
  const double L[3] = {0.37, 0.286, 0.273};
  double px = x - std::sin(th) * 0.16, py = y + std::cos(th) * 0.16, a = th + M_PI / 2;
  for (int i = 0; i < 3; ++i) {
    a += q[i];
    px += L[i] * std::cos(a);
    py += L[i] * std::sin(a);
  }
  return {px, py, a};
}

}  // namespace

TEST(Inspect, MassMatrixEqualsBulletsAndJacobianEqualsFiniteDifferences) {
  TempDir dir;
  const auto state = dir.write("state.json", stateJson());
  const std::string scenario_path = sourcePath("scenarios/demo/approach_joint_pd.yaml");
  const auto r = runCcsim("inspect '" + scenario_path + "' --state '" + state.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const scenario::Node out = scenario::parseYaml(r.out, "inspect output");
  for (const char* key : {"M_q", "c_q", "J_e", "ee_position", "ee_angle", "M_bar_star", "c_bar_star", "Jc_bar_star_T",
                          "Je_bar_star_T", "ordering"})
    EXPECT_NE(out.find(key), nullptr) << key;

  // Bullet's articulated-body mass matrix at the same configuration (an independent algorithm).
  char set[3][128];
  std::snprintf(set[0], sizeof set[0], "system.base.position_m=[%.17g, %.17g]", kX, kY);
  std::snprintf(set[1], sizeof set[1], "system.base.angle_deg=%.17g", kTh * 180 / M_PI);
  std::snprintf(set[2], sizeof set[2], "system.arm.initial_angles_deg=[%.17g, %.17g, %.17g]", kQ[0] * 180 / M_PI,
                kQ[1] * 180 / M_PI, kQ[2] * 180 / M_PI);
  const auto s = scenario::loadScenario(scenario_path, {{set[0]}, {set[1]}, {set[2]}, {"system.target.position_m=[50, 50]"}})
                     .scenario;
  plant::Plant plant(plant::describe(s));
  const std::vector<double> m_bullet = plant.massMatrix();
  const auto M = matrix(*out.find("M_q"));
  ASSERT_EQ(M.size(), 7u);
  for (std::size_t i = 0; i < 7; ++i)
    for (std::size_t j = 0; j < 7; ++j)  // two double-precision algorithms: agreement to ~1e-13
      EXPECT_NEAR(M[i][j], m_bullet[i * 7 + j], 1e-10) << i << "," << j;

  // J_e columns for the base pose and the joints by central differences of fk (h = 1e-6: error ~h² ≈ 1e-12).
  const auto J = matrix(*out.find("J_e"));
  const double h = 1e-6;
  auto column = [&](int which) {
    double xp = kX, yp = kY, thp = kTh, xm = kX, ym = kY, thm = kTh, qp[3], qm[3];
    for (int i = 0; i < 3; ++i) qp[i] = qm[i] = kQ[i];
    if (which == 0) { xp += h; xm -= h; }
    if (which == 1) { yp += h; ym -= h; }
    if (which == 2) { thp += h; thm -= h; }
    if (which >= 4) { qp[which - 4] += h; qm[which - 4] -= h; }
    const auto a = fk(xp, yp, thp, qp), b = fk(xm, ym, thm, qm);
    return std::array<double, 3>{(a[0] - b[0]) / (2 * h), (a[1] - b[1]) / (2 * h), (a[2] - b[2]) / (2 * h)};
  };
  for (int c : {0, 1, 2, 4, 5, 6}) {
    const auto col = column(c);
    for (int row = 0; row < 3; ++row) EXPECT_NEAR(J[row][c], col[row], 1e-9) << row << "," << c;
  }
  for (int row = 0; row < 3; ++row) EXPECT_EQ(J[row][3], 0.0);  // the wheel does not move the EE
  const auto ee = fk(kX, kY, kTh, kQ);
  EXPECT_NEAR(std::stod(out.find("ee_position")->items[0].scalar), ee[0], 1e-14);
  EXPECT_NEAR(std::stod(out.find("ee_position")->items[1].scalar), ee[1], 1e-14);
}

TEST(Inspect, BadStateFileNamesLineAndKey) {
  TempDir dir;
  const auto state = dir.write("state.json",
                               "{\"base\": {\"position\": [0, 0], \"angle\": 0, \"velocity\": [0, 0],\n"
                               "  \"angular_velocity\": \"fast\"},\n"
                               " \"wheels\": {\"angle\": [0], \"rate\": [0]},\n"
                               " \"joints\": {\"angle\": [0, 0], \"rate\": [0, 0, 0]}}\n");
  const auto r = runCcsim("inspect '" + sourcePath("scenarios/demo/approach_joint_pd.yaml") + "' --state '" +
                          state.string() + "'");
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.err.find(state.string() + ":2:23: base.angular_velocity: expected a finite number"), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find(state.string() + ":4:22: joints.angle: expected 3 numbers"), std::string::npos) << r.err;
}

namespace {

scenario::Node inspect(const TempDir& dir, const std::string& scenario_rel, const std::string& state_text) {
  const auto state = dir.write("state.json", state_text);
  const auto r = runCcsim("inspect '" + sourcePath(scenario_rel) + "' --state '" + state.string() + "'");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return scenario::parseYaml(r.out, "inspect output");
}

const char* kSpatialState7 =
    "{\"base\": {\"position\": [0.1, -0.2, 0.3], \"quaternion\": [0.9263205431062713, 0.1006870155550295, "
    "0.201374031110059, 0.3020610466650885], \"velocity\": [0.01, -0.02, 0.03], \"angular_velocity\": [0.01, 0.02, "
    "-0.03]},\n \"wheels\": {\"angle\": [0.1, 0.2, 0.3, 0.4], \"rate\": [1, -2, 3, -4]},\n"
    " \"joints\": {\"angle\": [%.17g, %.17g, %.17g, %.17g, %.17g, %.17g, %.17g], \"rate\": [0.1, 0.2, -0.1, 0.05, 0.0, "
    "-0.2, 0.3]}}\n";

std::string spatialState(const double q[7]) {
  char buf[1024];
  std::snprintf(buf, sizeof buf, kSpatialState7, q[0], q[1], q[2], q[3], q[4], q[5], q[6]);
  return buf;
}

}  // namespace

TEST(Inspect, TableOneDescribedSpatiallyGivesThePlanarDynamics) {
  // The same bodies through the spatial keys (scenarios/tests/table1_spatial.yaml): the planar rows and columns
  // [v_b.x, v_b.y, ω_b.z, q̇_rw, q̇] of the spatial M_q, c_q and J_e equal the planar ones. Two descriptions
  // of the scenario and two code paths; only rounding can differ (1e-13).
  TempDir dir;
  const auto planar = inspect(dir, "scenarios/demo/approach_joint_pd.yaml", stateJson());
  char spatial_state[512];
  std::snprintf(spatial_state, sizeof spatial_state,
                "{\"base\": {\"position\": [%.17g, %.17g, 0], \"quaternion\": [%.17g, 0, 0, %.17g], \"velocity\": "
                "[0.01, -0.02, 0], \"angular_velocity\": [0, 0, 0.03]},\n \"wheels\": {\"angle\": [0.3], \"rate\": [2.0]},\n"
                " \"joints\": {\"angle\": [%.17g, %.17g, %.17g], \"rate\": [0.1, 0.2, -0.1]}}\n",
                kX, kY, std::cos(kTh / 2), std::sin(kTh / 2), kQ[0], kQ[1], kQ[2]);
  const auto spatial = inspect(dir, "scenarios/tests/table1_spatial.yaml", spatial_state);
  const int idx[7] = {0, 1, 5, 6, 7, 8, 9};
  const auto Mp = matrix(*planar.find("M_q")), Ms = matrix(*spatial.find("M_q"));
  ASSERT_EQ(Ms.size(), 10u);
  for (int a = 0; a < 7; ++a)
    for (int b = 0; b < 7; ++b) EXPECT_NEAR(Ms[idx[a]][idx[b]], Mp[a][b], 1e-13) << a << "," << b;
  const auto cp = numbersOf(*planar.find("c_q")), cs = numbersOf(*spatial.find("c_q"));
  for (int a = 0; a < 7; ++a) EXPECT_NEAR(cs[idx[a]], cp[a], 1e-13) << a;
  const auto Jp = matrix(*planar.find("J_e")), Js = matrix(*spatial.find("J_e"));
  const int rows[3] = {0, 1, 5};
  for (int r = 0; r < 3; ++r)
    for (int b = 0; b < 7; ++b) EXPECT_NEAR(Js[rows[r]][idx[b]], Jp[r][b], 1e-13) << r << "," << b;
  EXPECT_NE(spatial.find("reduced_note"), nullptr);  // 3 joints cannot carry a 6-coordinate EE task
}

TEST(Inspect, SpatialSevenJointJacobianMatchesTheReportedEePose) {
  // J_e's joint columns against central differences of the EE position inspect itself reports at perturbed
  // joint angles (h = 1e-6: truncation ~h² ≈ 1e-12, rounding of 17-digit output ~1e-16/h ≈ 1e-10).
  TempDir dir;
  const double q0[7] = {0.3, -0.5, 0.4, 0.8, -0.2, 0.6, 0.1};
  const auto out = inspect(dir, "scenarios/tests/spatial_7joint.yaml", spatialState(q0));
  const auto J = matrix(*out.find("J_e"));
  ASSERT_EQ(J.size(), 6u);
  ASSERT_EQ(J[0].size(), 17u);  // 6 base + 4 wheels + 7 joints
  const double h = 1e-6;
  for (int j = 0; j < 7; ++j) {
    double qp[7], qm[7];
    for (int k = 0; k < 7; ++k) qp[k] = qm[k] = q0[k];
    qp[j] += h;
    qm[j] -= h;
    const auto ep = numbersOf(*inspect(dir, "scenarios/tests/spatial_7joint.yaml", spatialState(qp)).find("ee_position"));
    const auto em = numbersOf(*inspect(dir, "scenarios/tests/spatial_7joint.yaml", spatialState(qm)).find("ee_position"));
    for (int r = 0; r < 3; ++r) EXPECT_NEAR(J[r][10 + j], (ep[r] - em[r]) / (2 * h), 1e-8) << r << "," << j;
  }
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) EXPECT_EQ(J[r][c], r == c ? 1.0 : 0.0);  // eq. 11: v_e = v_b + ...
  // The reduced Euler-angle form: 9 controlled coordinates, 11 actuators, and an EE force maps to [0; I].
  const auto Mbar = matrix(*out.find("M_bar_star"));
  const auto JcT = matrix(*out.find("Jc_bar_star_T"));
  const auto JeT = matrix(*out.find("Je_bar_star_T"));
  ASSERT_EQ(Mbar.size(), 9u);
  ASSERT_EQ(JcT[0].size(), 11u);
  ASSERT_EQ(JeT.size(), 9u);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 6; ++c) EXPECT_NEAR(JeT[r][c], 0.0, 1e-12);
  for (int i = 0; i < 9; ++i)
    for (int k = 0; k < i; ++k) EXPECT_NEAR(Mbar[i][k], Mbar[k][i], 1e-10 * std::fabs(Mbar[i][i]));
}

// `--state /dev/zero` must not be read for ever (an unbounded read holds 2 GB after 15 s), and a state whose values
// overflow the dynamics must not print "-nan" into the JSON and exit 0. Only a regular file of at most 1 MiB is read,
// and a non-finite result is an error naming the entry (exit 3, like any bad state file).
TEST(Inspect, NonRegularStateFilesAndNonFiniteResultsAreRefused) {
  const std::string scenario = "'" + sourcePath("scenarios/demo/approach_joint_pd.yaml") + "'";
  const auto zero = runCcsim("inspect " + scenario + " --state /dev/zero");
  EXPECT_EQ(zero.exit_code, 3);
  EXPECT_NE(zero.err.find("/dev/zero: --state: a character device"), std::string::npos) << zero.err;
  EXPECT_TRUE(zero.out.empty());
  TempDir dir;
  const auto folder = runCcsim("inspect " + scenario + " --state '" + dir.path().string() + "'");
  EXPECT_EQ(folder.exit_code, 3);
  EXPECT_NE(folder.err.find("a directory"), std::string::npos) << folder.err;
  // Rates of 1e200 rad/s: the Coriolis terms are ~1e400, past double's range.
  const auto huge = dir.path() / "huge.json";
  {
    std::FILE* f = std::fopen(huge.c_str(), "w");
    ASSERT_NE(f, nullptr);
    std::fputs("{\"base\": {\"position\": [0, 0], \"angle\": 0, \"velocity\": [0, 0], \"angular_velocity\": 1e200},"
               " \"wheels\": {\"angle\": [0], \"rate\": [1e200]},"
               " \"joints\": {\"angle\": [0.3, 0.1, 0], \"rate\": [1e200, 1e200, 1e200]}}\n",
               f);
    std::fclose(f);
  }
  const auto r = runCcsim("inspect " + scenario + " --state '" + huge.string() + "'");
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.err.find("c_q[1] is not finite at this state"), std::string::npos) << r.err;
  EXPECT_EQ(r.out.find("nan"), std::string::npos);
}
