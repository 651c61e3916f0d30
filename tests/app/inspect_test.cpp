// `ccsim inspect` against independent truth: Bullet's mass matrix of the same system and state, and
// finite differences of closed-form forward kinematics.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "ccsim/plant/plant.hpp"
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

std::vector<std::vector<double>> matrix(const scenario::Node& n) {
  std::vector<std::vector<double>> m;
  for (const auto& row : n.items) {
    m.emplace_back();
    for (const auto& v : row.items) m.back().push_back(std::stod(v.scalar));
  }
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
  plant::Plant plant(s);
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
