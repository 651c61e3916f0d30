// The drives' limits (system.actuators.limits; docs/plant.md "Actuator limits") against independent truth: a torque
// commanded above the limit gives exactly the limit's accelerations (M⁻¹ τ_max from rest, one semi-implicit step), a
// wheel driven into its momentum capacity stops there within one step's increment while the total momentum stays
// what it was (the limit is internal), and the flags say when each drive limited.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "ccsim/plant/plant.hpp"
#include "ccsim/plant/from_scenario.hpp"
#include "ccsim/scenario/load.hpp"

using namespace ccsim;

namespace {

// The paper's system (one wheel, three links) at rest, the target out of reach, limits on.
scenario::Scenario limited(std::vector<scenario::Override> o) {
  o.push_back({"system.actuators.limits=true"});
  return scenario::loadScenario(std::string(CCSIM_SOURCE_DIR) + "/scenarios/demo/approach_joint_pd.yaml", o).scenario;
}

// The generalized velocities after the plant's one step from rest, in the mass matrix's ordering
// [v_x, v_y, ω_z, q̇_rw, q̇_1..3].
Eigen::VectorXd velocities(const plant::PlantState& st) {
  Eigen::VectorXd v(7);
  v << st.base_velocity_mps[0], st.base_velocity_mps[1], st.base_rate_radps, st.wheel_rate_radps[0],
      st.joint_rate_radps[0], st.joint_rate_radps[1], st.joint_rate_radps[2];
  return v;
}

// From rest the velocity terms vanish and one semi-implicit Euler step gives v = dt M⁻¹ τ exactly; round-off in
// Bullet's articulated-body pass and in M (agreed with an independent model to 2e-14, mass_matrix_test) stays far
// below 1e-9 of the largest velocity.
void expectOneStepFromRest(const scenario::Scenario& s, const ports::ActuatorCommand& cmd,
                           const Eigen::VectorXd& tau_expected) {
  plant::Plant p(plant::describe(s));
  const auto m = p.massMatrix();
  const Eigen::MatrixXd M = Eigen::Map<const Eigen::Matrix<double, 7, 7, Eigen::RowMajor>>(m.data());
  const Eigen::VectorXd expected = s.simulation.step_s * M.ldlt().solve(tau_expected);
  p.setCommand(cmd);
  p.step();
  const Eigen::VectorXd got = velocities(p.state());
  EXPECT_LE((got - expected).cwiseAbs().maxCoeff(), 1e-9 * expected.cwiseAbs().maxCoeff())
      << "got " << got.transpose() << "\nexpected " << expected.transpose();
}

}  // namespace

TEST(ActuatorLimits, JointTorqueAboveItsLimitGivesExactlyTheLimitsAcceleration) {
  const auto s = limited({{"system.arm.links.1.max_torque_Nm=0.5"}});
  Eigen::VectorXd tau = Eigen::VectorXd::Zero(7);
  tau(5) = -0.5;  // joint 2 at -max
  tau(4) = 0.2;   // joint 1 within its 3 N m
  expectOneStepFromRest(s, ports::ActuatorCommand{{0.0}, {0.2, -5.0, 0.0}}, tau);
  plant::Plant p(plant::describe(s));
  p.setCommand(ports::ActuatorCommand{{0.0}, {0.2, -5.0, 0.0}});
  p.step();
  const auto& st = p.state();
  EXPECT_EQ(st.joint_torque_applied_Nm, (std::vector<double>{0.2, -0.5, 0.0}));
  EXPECT_EQ(st.joint_torque_saturated, (std::vector<bool>{false, true, false}));
  EXPECT_EQ(st.wheel_torque_saturated, (std::vector<bool>{false}));
}

TEST(ActuatorLimits, WheelTorqueAboveItsLimitGivesExactlyTheLimitsAcceleration) {
  const auto s = limited({{"system.wheels.0.max_torque_Nm=0.05"}});
  Eigen::VectorXd tau = Eigen::VectorXd::Zero(7);
  tau(3) = 0.05;
  expectOneStepFromRest(s, ports::ActuatorCommand{{2.0}, {0.0, 0.0, 0.0}}, tau);
  plant::Plant p(plant::describe(s));
  p.setCommand(ports::ActuatorCommand{{2.0}, {0.0, 0.0, 0.0}});
  p.step();
  EXPECT_EQ(p.state().wheel_torque_applied_Nm, (std::vector<double>{0.05}));
  EXPECT_EQ(p.state().wheel_torque_saturated, (std::vector<bool>{true}));
  EXPECT_EQ(p.state().wheel_speed_saturated, (std::vector<bool>{false}));
}

TEST(ActuatorLimits, WithoutLimitsTheCommandIsApplied) {
  auto s = limited({});
  s.system.actuators.limits = false;
  plant::Plant p(plant::describe(s));
  p.setCommand(ports::ActuatorCommand{{50.0}, {40.0, -30.0, 20.0}});
  p.step();
  EXPECT_EQ(p.state().wheel_torque_applied_Nm, (std::vector<double>{50.0}));
  EXPECT_EQ(p.state().joint_torque_applied_Nm, (std::vector<double>{40.0, -30.0, 20.0}));
  EXPECT_EQ(p.state().joint_torque_saturated, (std::vector<bool>{false, false, false}));
}

// The wheel driven at its full torque into a momentum capacity of 0.05 N m s (ω_max = 5 rad/s at I_w = 0.01), the arm
// nearly massless (1e-6 kg links) so that the wheel and the base alone exchange momentum: the wheel's rate relative
// to the base grows at τ (1/I_w + 1/I_b), a step's increment of dt τ (1/I_w + 1/I_b) = 1.02e-3 rad/s.
TEST(ActuatorLimits, WheelStopsAtItsSpeedLimitAndMomentumIsConserved) {
  std::vector<scenario::Override> o = {{"system.wheels.0.max_momentum_Nms=0.05"}, {"system.wheels.0.max_torque_Nm=0.1"}};
  for (int j = 0; j < 3; ++j) {
    o.push_back({"system.arm.links." + std::to_string(j) + ".mass_kg=1e-6"});
    o.push_back({"system.arm.links." + std::to_string(j) + ".inertia_kgm2=1e-12"});
  }
  const auto s = limited(o);
  const double dt = s.simulation.step_s, tau = 0.1, limit = 5.0;
  const double increment = dt * tau * (1 / s.system.wheels[0].inertia_kgm2 + 1 / s.system.base.inertia_kgm2);
  plant::Plant p(plant::describe(s));
  const double l0 = p.state().angular_momentum_z_Nms;
  p.setCommand(ports::ActuatorCommand{{tau}, {0.0, 0.0, 0.0}});
  long first_at_limit = -1, speed_flags = 0, torque_flags = 0;
  double max_rate = 0, max_dl = 0, before = 0;
  const long n = std::lround(1.5 / dt);  // the limit is reached at ~0.49 s
  for (long k = 0; k < n; ++k) {
    before = p.state().wheel_rate_radps[0];
    p.step();
    const auto& st = p.state();
    const double rate = st.wheel_rate_radps[0];
    max_rate = std::max(max_rate, rate);
    max_dl = std::max(max_dl, std::fabs(st.angular_momentum_z_Nms - l0));
    // The flag of this step says whether the rate before it was at the limit (the torque then withheld).
    EXPECT_EQ(st.wheel_speed_saturated[0], before >= limit) << "step " << k;
    speed_flags += st.wheel_speed_saturated[0] ? 1 : 0;
    torque_flags += st.wheel_torque_saturated[0] ? 1 : 0;
    EXPECT_EQ(st.wheel_torque_applied_Nm[0], before >= limit ? 0.0 : tau);
    if (first_at_limit < 0 && rate >= limit) first_at_limit = k;
  }
  ASSERT_GT(first_at_limit, 0);
  // Reached when the analytic acceleration says (within a step), then held: above the limit by less than a step.
  EXPECT_NEAR(static_cast<double>(first_at_limit + 1) * increment, limit, increment);
  EXPECT_GE(max_rate, limit);
  EXPECT_LT(max_rate, limit + 1.01 * increment);
  EXPECT_NEAR(p.state().wheel_rate_radps[0], max_rate, 1e-12);
  EXPECT_EQ(speed_flags, n - 1 - first_at_limit);
  EXPECT_EQ(torque_flags, 0);  // the command never exceeded the torque limit
  // The withheld torque is internal, as was the applied one: had it been external the momentum would have changed by
  // τ t = 0.1 N m s over the saturated second. Round-off over 15000 steps of a ~0.05 N m s exchange: < 1e-12.
  EXPECT_LT(max_dl, 1e-12);
}
