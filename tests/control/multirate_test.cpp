// Multi-rate (docs/control.md, point 11): between spacecraft ticks the wheel torque is held and the joint
// torques still realise the EE rows of J̄c*ᵀ Q_c = Q_contr.
#include <gtest/gtest.h>

#include <cmath>

#include "ccsim/control/task_law.hpp"
#include "ccsim/scenario/load.hpp"

using namespace ccsim::control;

TEST(MultiRate, WheelTorqueHeldAndEeRowsRealisedBetweenSpacecraftTicks) {
  const auto s = ccsim::scenario::loadScenario(std::string(CCSIM_SOURCE_DIR) + "/scenarios/paper/fig5a_ccc_ideal.yaml",
                                               {{"controller.spacecraft_rate_hz=10"}})
                     .scenario;
  auto law = makeTaskSpaceController(s);
  auto& ccc = dynamic_cast<TaskSpaceController&>(*law);
  ccsim::ports::SensorReadings r;
  r.joint_angle_rad = s.system.arm.initial_angles_rad;
  r.joint_rate_radps = {0.02, -0.01, 0.03};
  r.wheel_rate_radps = {1.0};
  r.ee_position_m = {0.55, 0.41};
  r.ee_angle_rad = 95 * M_PI / 180;
  r.target_position_m = {0, 1.0895};
  ccsim::ports::ActuatorCommand first, later;
  law->update(r, true, first);  // a spacecraft tick: everything allocated together
  const double held = first.wheel_torque_Nm[0];
  r.t_s = 0.05;
  r.base_rate_radps = 0.01;     // the attitude loop would now ask for another wheel torque ...
  r.joint_rate_radps = {0.05, 0.02, -0.04};
  law->update(r, false, later);  // ... but this is a manipulator-only tick
  EXPECT_EQ(later.wheel_torque_Nm[0], held);
  const Eigen::MatrixXd& A = ccc.modelData().Jc_bar_star_T;
  Eigen::VectorXd q_c(4);
  q_c << later.wheel_torque_Nm[0], later.joint_torque_Nm[0], later.joint_torque_Nm[1], later.joint_torque_Nm[2];
  const Eigen::VectorXd realised = A * q_c;
  for (int i = 1; i < 4; ++i)  // the EE rows, to rounding of a 3×3 solve
    EXPECT_NEAR(realised(i), ccc.qContr()(i), 1e-10 * (1 + std::fabs(ccc.qContr()(i)))) << i;
  EXPECT_GT(std::fabs(realised(0) - ccc.qContr()(0)), 1e-9);  // the attitude row is what waits for its tick
}
